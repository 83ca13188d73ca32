statistics:
  algorithm: c-repair
  solved: true
  agents: 2
  runtime: 0.000127163
  flowtime: 10
  makespan: 5
  lb_flowtime: 10
  lb_makespan: 5
  flowtime_ratio: 1
  makespan_ratio: 1
  search_time: 5.1218e-05
  repair_time: 7.594499999999998e-05
  delta: 0.1
  order: fifo
  wait_adjustments: 0
  wait_steps: 0
  backward_shifts: 0
  path_length: 10
  scenario: good.yaml
schedule:
  agent0:
    - {x: 0, y: 0, t: 0}
    - {x: 2, y: 0, t: 2}
    - {x: 2, y: 1, t: 3}
    - {x: 3, y: 1, t: 4}
    - {x: 3, y: 2, t: 5}
    - {x: 3, y: 2, t: 700}
  agent1:
    - {x: 3, y: 0, t: 0}
    - {x: 2, y: 0, t: 1}
    - {x: 2, y: 2, t: 3}
    - {x: 0, y: 2, t: 5}
agents:
  agent0:
    wait_adjustments: 0
    wait_steps: 0
    backward_shifts: 0
  agent1:
    wait_adjustments: 0
    wait_steps: 0
    backward_shifts: 0
