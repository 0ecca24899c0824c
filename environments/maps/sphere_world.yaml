# A sphere world of the multi-obstacle follow-ups: four disks around the goal at the origin,
# starts every 45 degrees on the circle of radius 6.
name: sphere_world
description: "Sphere world: goal (0, 0), four disks of radius 0.5, starts on the circle of radius 6"
bounds: {lo: [-7, -7], hi: [7, 7]}
target: [0, 0]
obstacles:
  - {name: nw, type: circle, center: [-3, 3.5], radius: 0.5}
  - {name: ne, type: circle, center: [2.5, 2.5], radius: 0.5}
  - {name: sw, type: circle, center: [-2.5, -2], radius: 0.5}
  - {name: se, type: circle, center: [3.5, -2.5], radius: 0.5}
starts:  # (6 cos a, 6 sin a), a = k * 45 degrees
  - {name: ring_000, position: [6, 0]}
  - {name: ring_045, position: [4.242640687119285, 4.242640687119285]}
  - {name: ring_090, position: [0, 6]}
  - {name: ring_135, position: [-4.242640687119285, 4.242640687119285]}
  - {name: ring_180, position: [-6, 0]}
  - {name: ring_225, position: [-4.242640687119285, -4.242640687119285]}
  - {name: ring_270, position: [0, -6]}
  - {name: ring_315, position: [4.242640687119285, -4.242640687119285]}
controller:
  barrier_width: 0.5
