# The baselines suite: every shipped map, every contender that applies, under the same vehicle
# (2 m/s), noise models and terminal sets - the paper's hybrid controller and single barrier,
# the field's reactive baselines (CBF-QP filter with an isotropic and an anisotropic gain,
# Rimon-Koditschek navigation function, Khatib potential field), a second hybrid design and
# OMPL plan-and-track. Starts: the single barrier's saddles (where Theorem 2.6 bites), a grid
# of the free space, and on reis_disk a box behind the disk (Reis et al.'s deadlock basin for
# the anisotropic gain). The main job runs it after the paper suite (results/baselines/).
name: baselines
seed: 20261217
inapplicable: skip  # the navigation function off sphere worlds, the hybrids where they are refused
description: "Every shipped map: the hybrid controller against CBF-QP, navigation function, potential field, a second hybrid design, the single barrier and RRTConnect."
vehicle: {max_speed: 2}
environments:
  - {name: paper_ex52, file: ../../environments/maps/paper_ex52.yaml}
  - {name: reis_disk, file: ../../environments/maps/reis_disk.yaml}
  - {name: sphere_world, file: ../../environments/maps/sphere_world.yaml}
  - {name: sphere_disk, file: ../../environments/maps/sphere_disk.yaml}
  - {name: u_trap, file: ../../environments/maps/u_trap.yaml}
  - {name: hysteresis_rl, file: ../../environments/maps/hysteresis_rl.yaml}
  - {name: clutter, file: ../../environments/maps/clutter.yaml}
  - {name: narrow_gap, file: ../../environments/maps/narrow_gap.yaml}
  - {name: forest20, file: ../../environments/maps/forest20.yaml}
contenders:
  - {name: hybrid, controller: hybrid}
  - {name: avoidance-hybrid, controller: avoidance-hybrid}
  - {name: single-barrier, controller: single-barrier}
  # K = k I: the filter's boundary equilibrium behind a disk is a saddle (Reis et al.).
  - {name: cbf-qp, controller: cbf-qp, alpha: 1, k: 1}
  # K = diag(1, 5): k_t / k_e = 5 > 1 + D/r = 3 on reis_disk: the equilibrium attracts.
  - {name: cbf-qp-aniso, controller: cbf-qp, alpha: 1, kxx: 1, kxy: 0, kyy: 5}
  - {name: navigation-function, controller: navigation-function, kappa: 10}
  - {name: potential-field, controller: potential-field, k_att: 1, eta: 0.1, rho0: 1}
  - {name: rrtconnect, controller: "ompl:RRTConnect", plan_time: 2, plan_iterations: 20000,
     lookahead: 0.1, environments: [paper_ex52, reis_disk, u_trap]}
start_sets:
  # Every contender's saddles (the map's single-barrier V's, then each pure feedback's own,
  # named ...@<contender>), 0.5 mm offsets: below the first eps swept, since Theorem 2.6
  # holds a pure feedback from within eps of its stable manifold.
  - {name: saddle, kind: saddle, radius: 0.0005, count: 1, saddles: 2}
  - {name: grid, kind: grid, size: [4, 3], margin: 0.1}
  - {name: behind, kind: points, environments: [reis_disk],
     points: [[-2, 0.5], [-2, -0.5], [-1.5, 0.8], [-1.5, -0.8], [-1, 0.3], [-1, -0.3],
              [-0.6, 0.9], [-0.6, -0.9]]}
noise:
  - {kind: zero}
  - {kind: uniform, tau: 0.01}
  - {kind: binary, tau: 0.1}
  - {kind: separatrix}
  - {kind: mode-aware, tau: 0.01}
eps: {start: 0.001, stop: 0.2, per_decade: 2}   # 0.001, 0.00316, 0.01, 0.0316, 0.1, 0.2
trials: 2
horizon: 20
goal_radius: 0.25
tolerance: {threshold: 1.0, random_threshold: 0.9, resolution: 0.002}
arcs: {start_sets: [saddle, behind], noise: [zero, separatrix, mode-aware], eps: [0.0316], every: 5}
