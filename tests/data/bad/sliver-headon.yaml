# Issue 33, 1: two robots of radius 0.5 pass head-on 0.9e-6 deeper than touching
map: empty-12x3.map
agents:
  - {name: a, start: [0, 1], goal: [11, 1], radius: 0.5}
  - {name: b, start: [11, 2], goal: [0, 2], radius: 0.5}
