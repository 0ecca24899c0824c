# The plants suite: the same four maps driven by three plants - the paper's single integrator
# x' = u, the kinematic unicycle (realised by its look-ahead point, and by heading alignment)
# and the double integrator (velocity tracking) - every contender that applies, saddle starts
# and a start grid, the noise models. Every cell of one map entry drives one vehicle with the
# same bounds (2 m/s; unicycle 4 rad/s; double integrator 4 m/s^2) and one goal ball, so a
# contender's change across the entries of a map is the plant's doing. With the look-ahead
# realiser every contender sees the obstacles inflated by l = 0.1 m (its saddles, blades and
# planner included) while collisions are the body's on the map itself; the goal radius 0.25 m
# exceeds l, so a body whose look-ahead point reaches the target is inside the goal ball.
# The gaussian entry adds heading noise (0.05 rad) on the unicycles and velocity noise
# (0.05 m/s) on the double integrators to its position noise; the uniform one is position noise
# alone. The main job runs it after the baselines suite (results/plants/).
name: plants
seed: 20261218
inapplicable: skip
description: "Single integrator, unicycle (look-ahead and heading realisers) and double integrator on paper_ex52, hysteresis_rl, sphere_world and forest20: every contender that applies."
environments:
  - {name: paper_ex52-si, file: ../../environments/maps/paper_ex52.yaml,
     vehicle: {plant: single_integrator, max_speed: 2}}
  - {name: paper_ex52-uni, file: ../../environments/maps/paper_ex52.yaml,
     vehicle: {plant: unicycle, max_speed: 2, max_turn_rate: 4, look_ahead: 0.1}}
  - {name: paper_ex52-uni-heading, file: ../../environments/maps/paper_ex52.yaml,
     vehicle: {plant: unicycle, max_speed: 2, max_turn_rate: 4, realiser: heading, heading_gain: 4}}
  - {name: paper_ex52-di, file: ../../environments/maps/paper_ex52.yaml,
     vehicle: {plant: double_integrator, max_speed: 2, max_accel: 4, velocity_gain: 5}}
  - {name: hysteresis_rl-si, file: ../../environments/maps/hysteresis_rl.yaml,
     vehicle: {plant: single_integrator, max_speed: 2}}
  - {name: hysteresis_rl-uni, file: ../../environments/maps/hysteresis_rl.yaml,
     vehicle: {plant: unicycle, max_speed: 2, max_turn_rate: 4, look_ahead: 0.1}}
  - {name: hysteresis_rl-uni-heading, file: ../../environments/maps/hysteresis_rl.yaml,
     vehicle: {plant: unicycle, max_speed: 2, max_turn_rate: 4, realiser: heading, heading_gain: 4}}
  - {name: hysteresis_rl-di, file: ../../environments/maps/hysteresis_rl.yaml,
     vehicle: {plant: double_integrator, max_speed: 2, max_accel: 4, velocity_gain: 5}}
  - {name: sphere_world-si, file: ../../environments/maps/sphere_world.yaml,
     vehicle: {plant: single_integrator, max_speed: 2}}
  - {name: sphere_world-uni, file: ../../environments/maps/sphere_world.yaml,
     vehicle: {plant: unicycle, max_speed: 2, max_turn_rate: 4, look_ahead: 0.1}}
  - {name: sphere_world-uni-heading, file: ../../environments/maps/sphere_world.yaml,
     vehicle: {plant: unicycle, max_speed: 2, max_turn_rate: 4, realiser: heading, heading_gain: 4}}
  - {name: sphere_world-di, file: ../../environments/maps/sphere_world.yaml,
     vehicle: {plant: double_integrator, max_speed: 2, max_accel: 4, velocity_gain: 5}}
  - {name: forest20-si, file: ../../environments/maps/forest20.yaml,
     vehicle: {plant: single_integrator, max_speed: 2}}
  - {name: forest20-uni, file: ../../environments/maps/forest20.yaml,
     vehicle: {plant: unicycle, max_speed: 2, max_turn_rate: 4, look_ahead: 0.1}}
  - {name: forest20-uni-heading, file: ../../environments/maps/forest20.yaml,
     vehicle: {plant: unicycle, max_speed: 2, max_turn_rate: 4, realiser: heading, heading_gain: 4}}
  - {name: forest20-di, file: ../../environments/maps/forest20.yaml,
     vehicle: {plant: double_integrator, max_speed: 2, max_accel: 4, velocity_gain: 5}}
contenders:
  - {name: hybrid, controller: hybrid}
  - {name: avoidance-hybrid, controller: avoidance-hybrid}
  - {name: single-barrier, controller: single-barrier}
  - {name: cbf-qp, controller: cbf-qp, alpha: 1, k: 1}
  - {name: potential-field, controller: potential-field, k_att: 1, eta: 0.1, rho0: 1}
  - {name: rrtconnect, controller: "ompl:RRTConnect", plan_time: 2, plan_iterations: 20000,
     lookahead: 0.1, environments: [paper_ex52-si, paper_ex52-uni, paper_ex52-uni-heading,
                                    paper_ex52-di]}
  # OMPL's control planners plan for the unicycle's own dynamics and bounds (unicycle cells only).
  - {name: ompl-control-rrt, controller: "ompl-control:RRT", plan_time: 2, plan_iterations: 10000,
     lookahead: 0.1, environments: [paper_ex52-uni, paper_ex52-uni-heading, forest20-uni]}
  - {name: ompl-control-sst, controller: "ompl-control:SST", plan_time: 2, plan_iterations: 3000,
     lookahead: 0.1, environments: [paper_ex52-uni, paper_ex52-uni-heading, forest20-uni]}
start_sets:
  # Every contender's saddles (the map's single-barrier V's, then each pure feedback's own,
  # named ...@<contender>), 0.5 mm offsets: below the first eps swept, since Theorem 2.6
  # holds a pure feedback from within eps of its stable manifold.
  - {name: saddle, kind: saddle, radius: 0.0005, count: 1, saddles: 2}
  - {name: grid, kind: grid, size: [4, 3], margin: 0.1}
noise:
  - {kind: zero}
  - {kind: uniform, tau: 0.01}
  # Position noise as gaussian (sigma eps/2, clipped), plus the plant's own channel where it has
  # one: 0.05 rad on the heading of the unicycles, 0.05 m/s on the double integrator's velocity.
  - {kind: gaussian, tau: 0.01, heading_eps: 0.05, velocity_eps: 0.05}
  - {kind: separatrix}
  - {kind: mode-aware, tau: 0.01}
eps: {start: 0.001, stop: 0.2, per_decade: 2}   # 0.001, 0.00316, 0.01, 0.0316, 0.1, 0.2
trials: 2
horizon: 20
goal_radius: 0.25
tolerance: {threshold: 1.0, random_threshold: 0.9, resolution: 0.002}
arcs: {start_sets: [saddle], noise: [zero, separatrix], eps: [0.0316], every: 5}
