name: bad
dimension: 3
bounds: {lo: [-2, -2, -2], hi: [2, 2, 2]}
target: [1.5, 0, 0]
obstacles:
  - {name: crate, type: box, center: [0, 0, 0], size: [1, 1, 1], half_extents: [1, 1, 1]}
