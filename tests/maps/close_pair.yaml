# Two disks 0.3 apart (boundary to boundary), so their barrier supports of width 0.5 overlap and
# the single-barrier V has a saddle behind each. The hybrid construction anchors a wedge pair at
# each saddle and stays valid: close obstacles are not what breaks it (see bad_trap.yaml).
name: close_pair
description: "Two disks whose barrier supports (width 0.5) meet: gap 0.3 < 2 * 0.5"
bounds: {lo: [-1, -2], hi: [5, 2]}
target: [4, 0]
obstacles:
  - {name: upper, type: circle, center: [2, 0.55], radius: 0.4}
  - {name: lower, type: circle, center: [2, -0.55], radius: 0.4}
starts:
  - {name: s0, position: [0, 0]}
controller:
  barrier_width: 0.5
