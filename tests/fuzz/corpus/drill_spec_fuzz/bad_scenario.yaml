name: x
workload: swarm
scenario: {width: "-5"}
