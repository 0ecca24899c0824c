# A workspace disk of radius 0.
name: m
bounds: {lo: [-5, -5], hi: [5, 5]}
target: [0, 0]
workspace: {type: circle, center: [0, 0], radius: 0}
