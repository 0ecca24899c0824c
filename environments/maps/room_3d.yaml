# A 6 x 4 x 3 m room with furniture: a table and a shelf standing on the floor, a crate turned
# about the vertical, and a floor lamp (a cylinder). Target in the far corner above the floor.
name: room_3d
description: "a room with box furniture: table, shelf, rotated crate, lamp"
dimension: 3
bounds: {lo: [0, 0, 0], hi: [6, 4, 3]}
target: [5, 0.6, 1.2]
vehicle_radius: 0.1
obstacles:
  - {name: table, type: box, center: [3, 2, 0.4], size: [1.6, 0.9, 0.8]}
  - {name: shelf, type: box, center: [5.6, 2.2, 1.0], size: [0.4, 1.6, 2.0]}
  - name: crate
    type: box
    center: [1.5, 1.0, 0.5]
    size: [0.8, 0.6, 1.0]
    rotation: {axis: [0, 0, 1], angle: 0.6}
  - {name: lamp, type: cylinder, center: [1.0, 3.2, 0.75], radius: 0.15, length: 1.5}
starts:
  - {name: door, position: [0.5, 3.5, 1.5]}
  - {name: corner_high, position: [0.5, 0.5, 2.5]}
  - {name: over_table, position: [3, 2, 1.6]}
  - {name: by_lamp, position: [2.5, 3.5, 0.5]}
controller:
  barrier_width: 0.5
