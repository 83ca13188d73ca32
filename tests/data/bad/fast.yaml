map: ok.map
agents:
  - {start: [0, 0], goal: [3, 2], speed: 3}
  - {start: [3, 0], goal: [0, 2], speed: 3}
