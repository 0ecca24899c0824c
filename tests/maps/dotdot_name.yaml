# A name ".." (or with '/') would put result files outside their directory.
name: m
bounds: {lo: [-1, -1.5], hi: [4, 1.5]}
target: [3, 0]
obstacles:
  - {name: .., type: circle, center: [1, 0], radius: 0.1}
