map: cells-overflow.map
agents:
  - {start: [0, 0], goal: [1, 0]}
