# An obstacle crossing the workspace circle (inside the bounds, so only the disk
# check refuses it).
name: m
bounds: {lo: [-5, -5], hi: [5, 5]}
target: [0, 0]
workspace: {type: circle, center: [0, 0], radius: 4}
obstacles:
  - {name: a, type: circle, center: [1, 0], radius: 0.5}
  - {name: b, type: box, center: [3.5, 0], size: [1, 1]}
