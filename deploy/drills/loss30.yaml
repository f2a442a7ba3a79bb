# 30% uniform loss on every agent's radio (short- and long-range domains), on
# receipt, for 8 s; reliable QoS should repair nearly everything.
name: loss30
description: 30% uniform packet loss on every agent's radio for 8 s, then none
agents: 4
duration_s: 12
workload: probe
period_ms: 50
faults:
  - loss: {percent: 30, domains: [short_range, long_range]}
    at_s: 2
    until_s: 10
