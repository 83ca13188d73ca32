map: open.map
radius: 0.6
agents:
  - {start: [0, 0], goal: [4, 2]}
