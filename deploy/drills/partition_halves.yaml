# The swarm split into two halves that cannot hear each other for 5 s, then
# healed: messages of the split are lost (volatile history is only 64 deep
# per sender); time to recover = until every agent hears every other again.
name: partition_halves
description: partition into halves {a0,a1} | {a2,a3} for 5 s, then heal
agents: 4
duration_s: 12
workload: probe
faults:
  - partition: {groups: [[a0, a1], [a2, a3]]}
    at_s: 3
    until_s: 8
