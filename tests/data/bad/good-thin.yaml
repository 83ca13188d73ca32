map: ok.map
agents:
  - {start: [0, 0], goal: [3, 2], radius: 0.25}
  - {start: [3, 0], goal: [0, 2], radius: 0.25}
