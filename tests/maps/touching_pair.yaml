# Two disks that overlap (centres 0.7 apart, radii 0.4): no barrier width separates their
# supports, so B(min d) keeps a kink along their bisector and check-env refuses the hybrid
# construction (environments/README.md, "Close obstacles").
name: touching_pair
description: "Two overlapping disks: no per-obstacle barrier width separates them"
bounds: {lo: [-1, -2], hi: [5, 2]}
target: [4, 0]
obstacles:
  - {name: upper, type: circle, center: [2, 0.35], radius: 0.4}
  - {name: lower, type: circle, center: [2, -0.35], radius: 0.4}
starts:
  - {name: s0, position: [0, 1.5]}
controller:
  barrier_width: 0.5
