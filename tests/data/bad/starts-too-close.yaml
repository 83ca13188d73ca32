map: ok.map
radius: 0.6
agents:
  - {start: [0, 0], goal: [3, 2]}
  - {start: [1, 0], goal: [0, 2]}
