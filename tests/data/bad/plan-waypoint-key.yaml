schedule:
  agent0:
    - {x: 0, y: 0, t: 0}
    - {x: 3, y: 2, t: 5, z: 1}
  agent1:
    - {x: 3, y: 0, t: 0}
    - {x: 0, y: 2, t: 5}
