map: ok.map
speed: 5e-324
agents:
  - {start: [0, 0], goal: [3, 2]}
