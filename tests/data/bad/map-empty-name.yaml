map: ''
agents:
  - {start: [0, 0], goal: [3, 2]}
