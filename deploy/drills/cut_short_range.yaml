# One host loses its short-range domain only (map deltas), both ways, for 5 s;
# its long-range traffic (intents) goes on.
name: cut_short_range
description: cut a2's short-range domain (its RTPS ports) for 5 s
agents: 4
duration_s: 12
workload: probe
faults:
  - cut_domain: {hosts: [a2], domains: [short_range]}
    at_s: 3
    until_s: 8
