# Every field within its own limit, the product (5 x 10000 starts x 10000 repeats x 2 eps)
# far beyond the suite's 1e6 planned trials.
name: total
seed: 1
environments:
  - {name: ex51, example: "5.1"}
contenders:
  - {name: hybrid, controller: hybrid, mu: [2, 3, 4, 5, 6]}
start_sets:
  - {name: random, kind: random, count: 10000}
noise:
  - {kind: uniform, tau: 0.01}
eps: [0.01, 0.02]
trials: 10000
goal_radius: 0.05
