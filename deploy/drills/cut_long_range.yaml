# One host loses its long-range domain only (intents), both ways, for 5 s;
# its short-range traffic (map deltas) goes on.
name: cut_long_range
description: cut a2's long-range domain (its RTPS ports) for 5 s
agents: 4
duration_s: 12
workload: probe
faults:
  - cut_domain: {hosts: [a2], domains: [long_range]}
    at_s: 3
    until_s: 8
