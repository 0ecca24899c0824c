# Two billion repeats per start.
name: trials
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
  - {name: pts, kind: points, points: [[0, 1]]}
trials: 2000000000
