statistics:
  algorithm: hand
schedule:
  leader:
    - {x: 2, y: 1, t: 0}
    - {x: 13, y: 1, t: 11}
  follower:
    - {x: 0, y: 1, t: 0}
    - {x: 1, y: 1, t: 1}
    - {x: 11, y: 1, t: 11}
