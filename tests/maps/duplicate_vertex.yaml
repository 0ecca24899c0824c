# Repeated and collinear vertices: a repeated vertex is refused (zero-length edge); collinear
# vertices on a straight edge are fine (see the loader test).
name: m
bounds: {lo: [-1, -1.5], hi: [4, 1.5]}
target: [3, 0]
obstacles:
  - name: p
    type: polygon
    vertices: [[0, 0], [1, 0], [1, 0], [1, 1]]
