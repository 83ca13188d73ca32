# wfsim simulate result
mode: detect
hz: 240
tolerance: 1e-04
robot_contacts: 0
wall_contacts: 0
max_tracking_error: 1.1126200361033511e-07
simulated_time: 5
wall_time: 0.001
cpu_time: 0.001
steps: 1200
real_time_factor: 5000
disagreements: 0
execution: timed
all_reached: true
planned_flowtime: 10
executed_flowtime: 10
planned_makespan: 5
executed_makespan: 5
held_time: 0
dependencies: 0
graph_build_time: 0
scenario_digest: "e9b3b5530c1b956c"
plan_digest: "10f1f0177619fe26"
contacts:
  []
agents:
  agent0: {planned_arrival: 5, arrival: 5, held: 0, reached: true}
  agent1: {planned_arrival: 5, arrival: 5, held: 0, reached: true}
disagreement_list:
  []
