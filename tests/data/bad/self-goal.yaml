# A robot already at its goal (issue 32): one endpoint, legal; endpoints differ across robots.
map: ok.map
agents:
  - {start: [0, 0], goal: [3, 2]}
  - {start: [3, 0], goal: [3, 0]}
