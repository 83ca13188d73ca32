map: ok.map
agents:
  - {start: [0, 0], goal: [9, 2]}
