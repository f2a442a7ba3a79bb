# Restart the world: kill -9 at tick 50, start it again at tick 65 (5 ticks/s,
# counted from the drill's start, discovery included: the world is then near
# its step 35);
# it resumes the run from its last checkpoint (ground_world world
# --checkpoint FILE --resume: positions, visit counts, path lengths, step)
# and the agents, which kept their maps, go on.
name: restart_world
description: kill -9 the world at tick 50 (10 s), restart it from its checkpoint at tick 65 (13 s)
agents: 4
duration_s: 90
workload: swarm
tick_ms: 200
scenario: {width: "16", height: "16", seed: "3"}
faults:
  - restart_world: {}
    at_step: 50
    until_step: 65
