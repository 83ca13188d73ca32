# Issue 32: tasks and no robots exited 1 ("0/1 tasks delivered") instead of refusing the input.
map: {dimensions: [7, 5]}
agents: []
parking: [[0, 0]]
tasks:
  - {name: t0, release: 0, pickup: [2, 2], delivery: [4, 2]}
