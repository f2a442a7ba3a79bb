# Restart the world (kill -9, then start it again from its last checkpoint).
# Needs the swarm workload (the world and the drone agents of issue 4).
name: restart_world
description: kill -9 the world at step 40, restart it from its checkpoint at step 60
agents: 4
duration_s: 30
workload: swarm
tick_ms: 100
scenario: {width: 16, height: 16, seed: 3}
faults:
  - restart_world: {}
    at_step: 40
    until_step: 60
