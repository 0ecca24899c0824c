name: bad
dimension: 4
bounds: {lo: [-2, -2, -2], hi: [2, 2, 2]}
target: [1.5, 0, 0]
