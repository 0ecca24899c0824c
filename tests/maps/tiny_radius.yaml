# A radius far below what the distance queries resolve (1e-300): refused, radii >= 1e-6 m.
name: m
bounds: {lo: [-1, -1.5], hi: [4, 1.5]}
target: [3, 0]
obstacles:
  - {name: d, type: circle, center: [1, 0], radius: 1e-300}
