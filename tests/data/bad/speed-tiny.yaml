map: ok.map
speed: 1e-12
agents:
  - {start: [0, 0], goal: [3, 2]}
