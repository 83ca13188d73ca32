# agent0 rests at (2, 1) from t = 2; agent1 waits until t = 1e19, then walks through (2, 1).
map: open.map
agents:
  - {start: [0, 1], goal: [2, 1]}
  - {start: [2, 0], goal: [2, 2]}
