# A look-ahead distance <= 0
name: plants_bad
seed: 1
environments:
  - {name: ex52, file: ../../environments/maps/paper_ex52.yaml, vehicle: {plant: unicycle, max_speed: 2, look_ahead: 0}}
contenders:
  - {name: sb, controller: single-barrier}
noise:
  - {kind: zero}
eps: [0.01]
goal_radius: 0.25
start_sets:
  - {name: pts, kind: points, points: [[0, 1]]}
