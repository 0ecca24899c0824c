name: bad
dimension: 3
bounds: {lo: [-2, -2, -2], hi: [2, 2, 2]}
target: [1.5, 0, 0]
obstacles:
  - {name: rock, type: mesh, file: cube.ply, center: [0, 0, 0]}
