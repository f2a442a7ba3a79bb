name: [a]
agents: 2
