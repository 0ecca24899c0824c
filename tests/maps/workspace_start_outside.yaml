# A start in a corner of the bounds but outside the workspace disk.
name: m
bounds: {lo: [-5, -5], hi: [5, 5]}
target: [0, 0]
workspace: {type: circle, center: [0, 0], radius: 5}
starts:
  - {name: in, position: [0, -5]}
  - {name: corner, position: [4.5, 4.5]}
