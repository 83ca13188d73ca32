map: ok.map
agents:
  - {start: [0, zero], goal: [3, 2]}
