# kill -9 one drone agent and restart it 2 s later: does the run go on and
# finish, and what does the restarted agent know?
name: swarm_kill_restart
description: the swarm in real time, kill -9 agent a1 at 5 s, restart it at 7 s
agents: 4
duration_s: 90
workload: swarm
tick_ms: 200
scenario: {width: "16", height: "16", seed: "3"}
faults:
  - kill: {hosts: [a1]}
    at_s: 5
    until_s: 7
