# Mixed shapes: two rotated boxes, a convex pentagon and a non-convex L, at least 1.2 apart from
# each other (boundary to boundary), between starts on x = 0 and the target at (10, 0).
name: clutter
description: "Two rotated boxes, a convex pentagon, a non-convex L; gaps >= 1.2"
bounds: {lo: [-1, -5], hi: [11, 5]}
target: [10, 0]
obstacles:
  - {name: crate_a, type: box, center: [2.5, 1.5], size: [1.0, 0.6], angle_deg: 30}
  - {name: crate_b, type: box, center: [3.0, -1.4], size: [0.8, 1.4], angle_deg: -20}
  - name: pentagon  # regular, circumradius 0.7 about (6.2, 0.3), a vertex pointing up
    type: polygon
    vertices: [[6.2, 1.0], [5.5343, 0.5163], [5.7886, -0.2663], [6.6114, -0.2663], [6.8657, 0.5163]]
  - name: ell  # non-convex: decomposed into convex parts by the loader
    type: polygon
    vertices: [[5.5, -3.8], [7.5, -3.8], [7.5, -3.2], [6.1, -3.2], [6.1, -1.6], [5.5, -1.6]]
starts:
  - {name: w_0, position: [0, 0]}
  - {name: w_p2, position: [0, 2]}
  - {name: w_m2, position: [0, -2]}
start_regions:
  - {name: west, lo: [-1, -4], hi: [0, 4], count: 20}
controller:
  barrier_width: 0.5
