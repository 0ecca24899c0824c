name: bad
dimension: 3
bounds: {lo: [-2, -2, -2], hi: [2, 2, 2]}
target: [0, 0, 0.4]
obstacles:
  - {name: post, type: cylinder, center: [0, 0, 0], radius: 0.5, length: 1}
