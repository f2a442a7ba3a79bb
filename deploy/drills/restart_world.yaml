# Restart the world: kill -9 at step 25, start it again at step 40 (5 ticks/s);
# it resumes the run from its last checkpoint (ground_world world
# --checkpoint FILE --resume: positions, visit counts, path lengths, step)
# and the agents, which kept their maps, go on.
name: restart_world
description: kill -9 the world at step 25, restart it from its checkpoint at step 40
agents: 4
duration_s: 40
workload: swarm
tick_ms: 200
scenario: {width: "16", height: "16", seed: "3"}
faults:
  - restart_world: {}
    at_step: 25
    until_step: 40
