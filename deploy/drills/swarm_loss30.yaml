# The real swarm (ground_world world + drone_agent per host, real time at
# 5 ticks/s) under 30% loss on every agent's radio for 8 s; exploration is
# compared with `ground_world run` on the same scenario and seed.
name: swarm_loss30
description: the swarm in real time, 30% loss on every agent's radio for 8 s
agents: 4
duration_s: 90
workload: swarm
tick_ms: 200
scenario: {width: "16", height: "16", seed: "3"}
faults:
  - loss: {percent: 30}
    at_s: 4
    until_s: 12
