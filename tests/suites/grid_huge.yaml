# A 100000 x 100000 start grid.
name: grid
seed: 1
environments:
  - {name: ex51, example: "5.1"}
contenders:
  - {name: hybrid, controller: hybrid}
noise:
  - {kind: zero}
eps: [0.01]
goal_radius: 0.05
start_sets:
  - {name: grid, kind: grid, size: [100000, 100000]}
