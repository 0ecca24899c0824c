# An unknown plant lists the known ones
name: plants_bad
seed: 1
environments:
  - {name: ex52, file: ../../environments/maps/paper_ex52.yaml, vehicle: {plant: car, max_speed: 2}}
contenders:
  - {name: sb, controller: single-barrier}
noise:
  - {kind: zero}
eps: [0.01]
goal_radius: 0.25
start_sets:
  - {name: pts, kind: points, points: [[0, 1]]}
