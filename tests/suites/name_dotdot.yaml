# A start set named '..' put its arc files outside arcs/.
name: dotdot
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
  - {name: .., kind: points, points: [[0, 1]]}
