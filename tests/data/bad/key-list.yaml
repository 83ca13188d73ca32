map: ok.map
[a, b]: 1
agents:
  - {start: [0, 0], goal: [3, 2]}
