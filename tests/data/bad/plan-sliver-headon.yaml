statistics:
  algorithm: hand
schedule:
  a:
    - {x: 0, y: 1, t: 0}
    - {x: 11, y: 1, t: 11}
  b:
    - {x: 11, y: 2, t: 0}
    - {x: 10, y: 1.9999991, t: 1.0000001}
    - {x: 1, y: 1.9999991, t: 10.0000001}
    - {x: 0, y: 2, t: 11.0000002}
