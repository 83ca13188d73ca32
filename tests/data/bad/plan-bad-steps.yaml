statistics: {}
schedule:
  agent1: "steps of 1 from 1,2: R1"
  agent0: "steps of 1 from 0,0: Q3"
