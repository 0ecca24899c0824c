# The 3-D suite: the shipped 3-D maps (the paper's Example 5.2 lifted to a ball, a sphere
# forest, a room with box furniture, a mesh obstacle beside a capsule), every contender with a
# 3-D construction, saddle starts (the single-barrier V's saddles in R^3, then each pure
# feedback's own, with offsets along the stable curve and across the unstable plane) and a 3-D
# start grid, every noise model. Every
# cell drives the single integrator x' = sat(u) in R^3 at 2 m/s and is judged by the same goal
# ball, collision set and workspace box. The separatrix entry is the Theorem 2.6 adversary in
# R^3 (core/stable_manifold_adversary.hpp): it pushes the measurement across the stable curve
# of the contender's own saddle (a hybrid's: the V saddle), within the plane across it. The
# main job runs it after the plants suite (results/3d/).
name: 3d
seed: 20261219
inapplicable: skip
description: "3-D workspaces: ball_ex52_3d, sphere_forest_3d, room_3d, mesh_3d; every contender with a 3-D construction."
vehicle: {plant: single_integrator, max_speed: 2}
environments:
  - {name: ball_ex52_3d, file: ../../environments/maps/ball_ex52_3d.yaml}
  - {name: sphere_forest_3d, file: ../../environments/maps/sphere_forest_3d.yaml}
  - {name: room_3d, file: ../../environments/maps/room_3d.yaml}
  - {name: mesh_3d, file: ../../environments/maps/mesh_3d.yaml}
contenders:
  - {name: hybrid, controller: hybrid}
  # The same construction with the wider hysteresis of Example 5.1 (mu 2, lambda 0.7) instead of
  # the maps' own (ball_ex52_3d: the paper's mu 1.1, lambda 0.09, a jump margin near 2 mm).
  - {name: hybrid-mu2, controller: hybrid, mu: 2, lambda: 0.7}
  - {name: avoidance-hybrid, controller: avoidance-hybrid}
  - {name: single-barrier, controller: single-barrier}
  - {name: cbf-qp, controller: cbf-qp, alpha: 1, k: 1}
  - {name: potential-field, controller: potential-field, k_att: 1, eta: 0.1, rho0: 1}
  - {name: navigation-function, controller: navigation-function}
  - {name: rrtconnect, controller: "ompl:RRTConnect", plan_time: 2, plan_iterations: 20000,
     lookahead: 0.1}
start_sets:
  # The map's single-barrier V saddles, then each pure feedback's own (named ...@<contender>),
  # 0.5 mm offsets: below the first eps swept.
  - {name: saddle, kind: saddle, radius: 0.0005, count: 1, saddles: 2}
  - {name: grid, kind: grid, size: [3, 3, 2], margin: 0.2}
noise:
  - {kind: zero}
  - {kind: uniform, tau: 0.01}
  - {kind: gaussian, tau: 0.01}
  - {kind: binary, tau: 0.1}
  - {kind: separatrix}
  - {kind: mode-aware, tau: 0.01}
eps: {start: 0.001, stop: 0.2, per_decade: 2}   # 0.001, 0.00316, 0.01, 0.0316, 0.1, 0.2
trials: 2
horizon: 20
goal_radius: 0.25
tolerance: {threshold: 1.0, random_threshold: 0.9, resolution: 0.005}
arcs: {start_sets: [saddle], noise: [zero, separatrix], eps: [0.0316], every: 5}
