# wfsim simulate result
mode: detect
hz: 240
tolerance: 1e-04
robot_contacts: 0
wall_contacts: 0
max_tracking_error: 1.1126200361033511e-07
simulated_time: 10
wall_time: 0.05507397
cpu_time: 0.003101
steps: 2400
real_time_factor: 181.57398132003195
disagreements: 0
delays:
  - {agent: agent1, at: 1, duration: 1}
slowdown: {probability: 0.5, factor: 2, seed: 3}
contacts:
  []
disagreement_list:
  []
