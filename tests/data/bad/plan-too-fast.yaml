schedule:
  agent0:
    - {x: 0, y: 0, t: 0}
    - {x: 3, y: 0, t: 0.5}
    - {x: 3, y: 2, t: 2.5}
  agent1:
    - {x: 3, y: 0, t: 0}
    - {x: 3, y: 0, t: 4}
    - {x: 0, y: 0, t: 7}
    - {x: 0, y: 2, t: 9}
