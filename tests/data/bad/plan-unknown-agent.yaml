schedule:
  agent0:
    - {x: 0, y: 0, t: 0}
  agent1:
    - {x: 3, y: 0, t: 0}
  agent7:
    - {x: 3, y: 0, t: 0}
