# One mesh obstacle (a regular icosahedron read from icosahedron.obj, scaled to circumradius
# 0.8 m and turned) between the starts and the target, with a capsule and a cylinder beside it.
name: mesh_3d
description: "an icosahedron mesh, a capsule and a cylinder in [-3, 3]^3"
dimension: 3
bounds: {lo: [-3, -3, -3], hi: [3, 3, 3]}
target: [2.5, 0, 0]
vehicle_radius: 0.0
obstacles:
  - name: icosahedron
    type: mesh
    file: icosahedron.obj
    center: [0, 0, 0]
    scale: 0.8
    rotation: {axis: [0, 1, 1], angle: 0.3}
  - {name: bar, type: capsule, center: [0, 2.0, 0], radius: 0.3, length: 1.2,
     rotation: {axis: [1, 0, 0], angle: 1.5707963267948966}}
  - {name: post, type: cylinder, center: [0, -1.8, 0], radius: 0.3, length: 1.2,
     quaternion: [1, 0, 0, 0]}
starts:
  - {name: west, position: [-2.5, 0, 0]}
  - {name: west_off, position: [-2.5, 0.5, 0.5]}
  - {name: high, position: [-2, -0.5, 1.5]}
controller:
  barrier_width: 0.5
