# A target the vehicle (radius 0.5) cannot reach inside the workspace disk.
name: m
bounds: {lo: [-5, -5], hi: [5, 5]}
target: [0, 3.8]
vehicle_radius: 0.5
workspace: {type: circle, center: [0, 0], radius: 4}
