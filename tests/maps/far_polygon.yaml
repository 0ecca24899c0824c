# A polygon with vertices near 1e200 failed with "zero area" and no FILE:LINE.
name: m
bounds: {lo: [-1, -1.5], hi: [4, 1.5]}
target: [3, 0]
obstacles:
  - name: p
    type: polygon
    vertices: [[0, 0], [1e200, 0], [1e200, 1e200]]
