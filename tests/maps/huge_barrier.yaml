# Barrier_width 4294967296 grew memory and time without bound. Now it must lie
# within 1e-3 - 10 workspace diagonals.
name: m
bounds: {lo: [-1, -1.5], hi: [4, 1.5]}
target: [3, 0]
obstacles:
  - {name: d, type: circle, center: [1, 0], radius: 0.1}
controller:
  barrier_width: 4294967296
