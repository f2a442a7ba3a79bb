# The real swarm split into halves for 6 s, then healed.
name: swarm_partition_halves
description: the swarm in real time, partitioned into halves from 4 s to 10 s
agents: 4
duration_s: 90
workload: swarm
tick_ms: 200
scenario: {width: "16", height: "16", seed: "3"}
faults:
  - partition: {groups: [[a0, a1], [a2, a3]]}
    at_s: 4
    until_s: 10
