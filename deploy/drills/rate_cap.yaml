# Bandwidth cap: tc tbf on the egress of two agents (64 kbit/s) for 6 s.
name: rate_cap
description: 64 kbit/s egress cap (tc tbf) on a0 and a1 for 6 s
agents: 4
duration_s: 12
workload: probe
faults:
  - rate: {rate: 64kbit, hosts: [a0, a1]}
    at_s: 3
    until_s: 9
