# A disk wholly outside the workspace gave a false critical point and "target
# clearance 0". Now refused, naming the obstacle.
name: m
bounds: {lo: [-1, -1], hi: [1, 1]}
target: [0.5, 0]
obstacles:
  - {name: d, type: circle, center: [1000, 0], radius: 0.1}
