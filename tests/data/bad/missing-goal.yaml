map: ok.map
agents:
  - {start: [0, 0]}
