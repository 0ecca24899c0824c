# A suite of one trial (Example 5.1, hybrid, no noise): for tests of the result directory.
name: tiny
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
  - {name: pts, kind: points, points: [[0.5, 1]]}
