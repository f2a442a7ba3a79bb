# kill -9 one agent and restart it 2 s later; recovery = until the restarted
# agent and every other hear each other again.
name: kill_restart
description: kill -9 agent a1 at 3 s, restart it at 5 s
agents: 4
duration_s: 12
workload: probe
faults:
  - kill: {hosts: [a1]}
    at_s: 3
    until_s: 5
