# Issue 32: a task released at 1e16, where doubles are 2 apart: lifelong said "1/1 tasks delivered,
# service time 0" and its own validate refused the run.
map: {dimensions: [7, 5], obstacles: [[3, 2]]}
agents:
  - {name: a, start: [0, 0]}
  - {name: b, start: [0, 4]}
tasks:
  - {name: t0, release: 1e16, pickup: [2, 2], delivery: [4, 2]}
