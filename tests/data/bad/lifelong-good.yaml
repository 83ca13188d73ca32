map: {dimensions: [9, 3], obstacles: [[4, 1]]}
agents:
  - {name: a, start: [0, 0]}
  - {name: b, start: [0, 2], radius: 0.3}
parking: [[0, 0], [0, 2], [8, 1]]
tasks:
  - {name: t0, release: 0, pickup: [2, 0], delivery: [6, 2]}
  - {name: t1, release: 1.5, pickup: [6, 0], delivery: [2, 2]}
