map: ok.map
agents:
  - {start: [0, 0], goal: [3, 2]}
  - {start: [3, 0], goal: [0, 2]}
