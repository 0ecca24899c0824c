# 1000 * count overflowed a signed int in suite_plan.cpp and gave one start.
name: overflow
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
  - {name: random, kind: random, count: 3000000}
