# The workspace is a disk or nothing (the box is `bounds`).
name: m
bounds: {lo: [-5, -5], hi: [5, 5]}
target: [0, 0]
workspace: {type: box, center: [0, 0], radius: 4}
