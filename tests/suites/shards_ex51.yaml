# A small suite of several trial groups (Example 5.1, two contenders, zero and uniform noise, two
# eps) for the shard and merge tests: seconds under the sanitizers, where the smoke suite takes
# minutes.
name: shards
seed: 7
environments:
  - {name: ex51, example: "5.1"}
contenders:
  - {name: hybrid, controller: hybrid}
  - {name: switching, controller: switching}
noise:
  - {kind: zero}
  - {kind: uniform, tau: 0.01}
eps: [0.01, 0.05]
trials: 2
goal_radius: 0.1
start_sets:
  - {name: pts, kind: points, points: [[0.5, 1], [-0.3, 0.8]]}
