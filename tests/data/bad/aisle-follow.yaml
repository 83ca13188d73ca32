# Issue 33, 2: a follower one cell behind its leader in an aisle (touching, radius 0.5)
map: aisle.map
agents:
  - {name: leader, start: [2, 1], goal: [13, 1], radius: 0.5}
  - {name: follower, start: [0, 1], goal: [11, 1], radius: 0.5}
