# wfsim simulate result
mode: detect
hz: 240
tolerance: 1e-04
robot_contacts: 0
wall_contacts: 0
max_tracking_error: 1.1126200361033511e-07
simulated_time: 7
wall_time: 0.002759143
cpu_time: 0.002737
steps: 1680
real_time_factor: 2537.019647042578
disagreements: 0
delays:
  - {agent: agent0, at: 1, duration: 2}
contacts:
  []
disagreement_list:
  []
