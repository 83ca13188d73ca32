map: ok.map
radius: 0.3
radius: 0.4
agents:
  - {start: [0, 0], goal: [3, 2]}
