# A 3-D sphere world: ten pairwise disjoint balls (gaps >= 0.6 m) inside the box, the target on
# the +x side and starts on the -x side, so that trajectories thread the forest. Every obstacle
# is a sphere, as navigation functions on sphere worlds require.
name: sphere_forest_3d
description: "ten disjoint spheres in [-5, 5]^3, target (4, 0, 0)"
dimension: 3
bounds: {lo: [-5, -5, -5], hi: [5, 5, 5]}
target: [4, 0, 0]
vehicle_radius: 0.0
obstacles:
  - {name: s0, type: sphere, center: [-1.31, 0.27, -0.78], radius: 0.58}
  - {name: s1, type: sphere, center: [0.63, -2.61, -2.92], radius: 0.65}
  - {name: s2, type: sphere, center: [-1.2, -1.59, 2.97], radius: 0.54}
  - {name: s3, type: sphere, center: [1.68, -0.14, 0.83], radius: 0.45}
  - {name: s4, type: sphere, center: [0.67, 2.21, 0.14], radius: 0.62}
  - {name: s5, type: sphere, center: [0.86, -2.62, 1.55], radius: 0.58}
  - {name: s6, type: sphere, center: [1.8, 2.79, 2.43], radius: 0.57}
  - {name: s7, type: sphere, center: [-2.06, 1.8, -0.54], radius: 0.45}
  - {name: s8, type: sphere, center: [-1.03, 1.61, 2.24], radius: 0.41}
  - {name: s9, type: sphere, center: [-0.95, -2.54, 0.6], radius: 0.41}
starts:
  - {name: west, position: [-4, 0, 0]}
  - {name: west_up, position: [-4, 0.5, 1.5]}
  - {name: west_down, position: [-4, -1, -1.5]}
  - {name: behind_s0, position: [-2.2, 0.4, -1.1]}
  - {name: behind_s3, position: [1, -0.1, 0.6]}
controller:
  barrier_width: 0.5
