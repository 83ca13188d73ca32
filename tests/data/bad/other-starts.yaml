# The same map and names as good.yaml, other endpoints: a plan of one is not a plan of the other.
map: ok.map
agents:
  - {start: [0, 2], goal: [3, 0]}
  - {start: [3, 2], goal: [0, 0]}
