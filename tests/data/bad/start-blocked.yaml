map: ok.map
agents:
  - {start: [1, 1], goal: [3, 2]}
