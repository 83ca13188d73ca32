map: ../../../../../../../../etc/passwd
agents:
  - {start: [0, 0], goal: [3, 2]}
