# Two pure feedbacks on Example 5.2 with saddle starts: the start set holds the map's V saddles
# and the CBF-QP filter's own (named ...@cbf-qp), so summary_by_tag.csv has two tags per cell;
# the grid set has none and no rows there.
name: start_tags
seed: 5
environments:
  - {name: paper_ex52, file: ../../environments/maps/paper_ex52.yaml, vehicle: {max_speed: 2}}
contenders:
  - {name: single-barrier, controller: single-barrier}
  - {name: cbf-qp, controller: cbf-qp, alpha: 1, k: 1}
start_sets:
  - {name: saddle, kind: saddle, radius: 0.0005, count: 1}
  - {name: grid, kind: grid, size: [2, 2], margin: 0.2}
noise:
  - {kind: zero}
  - {kind: separatrix}
eps: [0.001]
horizon: 10
goal_radius: 0.25
