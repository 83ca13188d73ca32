map: ok.map
radius: 1e308
agents:
  - {start: [0, 0], goal: [3, 2]}
