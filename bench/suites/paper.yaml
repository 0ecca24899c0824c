# The default suite ("paper"): Examples 5.1 and 5.2 of Sanfelice et al. and the other shipped
# maps; the three contender families (the hybrid controller with the map's parameters and with a
# wider hysteresis, the single-barrier gradient flow, OMPL plan-and-track with RRTConnect, RRT*
# and RRTConnect replanning every 0.5 s); zero, uniform, binary and both adversarial noise models
# over an eps grid; the saddle starts and a start grid. The README's main command runs it.
name: paper
seed: 20261216
inapplicable: skip  # e.g. the single barrier on Example 5.1, the hybrid where its construction has traps
description: "Examples 5.1 and 5.2 and the shipped maps: hybrid vs single barrier vs OMPL plan-and-track under measurement noise."
# One vehicle per map for every contender: x' = sat(u) with |x'| <= 2 m/s (radial saturation,
# core/single_integrator.hpp). 2 m/s clips the gradient flows only where they are fast (the
# first metres, where |x - x_t| > 2, and next to a barrier, where a held measurement gave the
# unbounded flows 20-500 m/s); it is what the tracker reaches with lookahead 0.1 m and gain
# 20 1/s; and every map's run ends well inside the 20 s horizon. Example 5.1 stays the paper's
# unbounded x' = u, so its numbers reproduce the paper's.
environments:
  - {name: ex51, example: "5.1"}
  - {name: paper_ex52, file: ../../environments/maps/paper_ex52.yaml, vehicle: {max_speed: 2}}
  - {name: sphere_world, file: ../../environments/maps/sphere_world.yaml, vehicle: {max_speed: 2}}
  - {name: forest20, file: ../../environments/maps/forest20.yaml, vehicle: {max_speed: 2}}
  - {name: clutter, file: ../../environments/maps/clutter.yaml, vehicle: {max_speed: 2}}
  - {name: narrow_gap, file: ../../environments/maps/narrow_gap.yaml, vehicle: {max_speed: 2}}
contenders:
  - {name: hybrid, controller: hybrid}
  # The map paper_ex52 carries the paper's Figure 5 parameters (mu 1.1, lambda 0.09); the other
  # maps use mu 2, lambda 0.7. hybrid-wide runs paper_ex52 with the wider hysteresis, and the
  # hysteresis grid shows how Example 5.1's tolerance follows its margins.
  - {name: hybrid-wide, controller: hybrid, mu: 2, lambda: 0.7, gamma: 0.5,
     environments: [paper_ex52]}
  - {name: hyst, controller: hybrid, mu: [1.5, 3], lambda: 0.4, gamma: 0.5, environments: [ex51]}
  - {name: switching, controller: switching}
  - {name: single-barrier, controller: single-barrier}
  # The trackers drive at the vehicle's bound (no max_speed of their own).
  - {name: rrtconnect, controller: "ompl:RRTConnect", plan_time: 2, plan_iterations: 20000,
     lookahead: 0.1}
  - {name: rrtstar, controller: "ompl:RRTstar", plan_time: 2, plan_iterations: 1500,
     lookahead: 0.1, environments: [paper_ex52]}
  - {name: rrtconnect-replan, controller: "ompl:RRTConnect", plan_time: 2, plan_iterations: 20000,
     lookahead: 0.1, replan_period: 0.5, environments: [paper_ex52]}
start_sets:
  # Every contender's saddles (the map's single-barrier V's, then each pure feedback's own,
  # named ...@<contender>), 0.5 mm offsets: below the first eps swept, since Theorem 2.6
  # holds a pure feedback from within eps of its stable manifold.
  - {name: saddle, kind: saddle, radius: 0.0005, count: 1, saddles: 4}
  - {name: grid, kind: grid, size: [5, 4], margin: 0.1}
noise:
  - {kind: zero}
  - {kind: uniform, tau: 0.01}
  - {kind: binary, tau: 0.1}
  - {kind: separatrix}
  - {kind: mode-aware, tau: 0.01}
eps: {start: 0.001, stop: 0.2, per_decade: 3}   # 0.001, 0.00215, 0.00464, 0.01, ... 0.1, 0.2
trials: 2
horizon: 20
goal_radius: 0.25
tolerance: {threshold: 1.0, random_threshold: 0.9, resolution: 0.001}
arcs: {start_sets: [saddle], noise: [zero, separatrix, mode-aware], eps: [0.00464, 0.0464], every: 5}
