# Two agents swap the ends of a 3x1 corridor: each goal is the other's start.
map: corridor.map
agents:
  - {start: [0, 0], goal: [2, 0]}
  - {start: [2, 0], goal: [0, 0]}
