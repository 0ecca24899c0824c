# A needle: a triangle 2 m long and 3e-9 m high passes the simplicity test (its tolerance is
# 1e-9 of the extent) but has almost no area. Refused as degenerate: a polygon's area must be
# at least 1e-9 x extent^2.
name: m
bounds: {lo: [-1, -1.5], hi: [4, 1.5]}
target: [3, 0]
obstacles:
  - name: p
    type: polygon
    vertices: [[0, 0], [2, 0], [1, 0.000000003]]
