# Valid: agent1 waits at its start until t = 1e12, after agent0 has cleared the way.
schedule:
  agent0:
    - {x: 0, y: 1, t: 0}
    - {x: 1, y: 1, t: 1}
    - {x: 1, y: 2, t: 2}
    - {x: 2, y: 2, t: 3}
    - {x: 2, y: 1, t: 4}
  agent1:
    - {x: 2, y: 0, t: 0}
    - {x: 2, y: 0, t: 1e12}
    - {x: 3, y: 0, t: 1000000000001}
    - {x: 3, y: 2, t: 1000000000003}
    - {x: 2, y: 2, t: 1000000000004}
