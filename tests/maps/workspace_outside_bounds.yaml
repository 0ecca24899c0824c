# A workspace disk must lie inside the bounds (this one crosses x = 5).
name: m
bounds: {lo: [-5, -5], hi: [5, 5]}
target: [0, 0]
workspace: {type: circle, center: [1, 0], radius: 4.5}
