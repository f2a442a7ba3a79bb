name: x
agents: 3
faults:
  - delay: {delay_ms: 50, jitter_ms: 10}
    at_step: 42949673
