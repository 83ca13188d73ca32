map: {dimensions: [9, 3]}
agents:
  - {name: a, start: [0, 0]}
parking: [[0, 0], [8, 1]]
tasks:
  - {name: t0, release: 0.5, pickup: [8, 1], delivery: [6, 2]}
