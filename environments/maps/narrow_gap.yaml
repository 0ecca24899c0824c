# A plain passage (issue 9, section 3): two disks of radius 1 whose boundaries are 0.5 apart, less
# than twice the barrier width 1, with the target beyond the gap. With one width the barrier
# supports of the two disks would meet and B(min d) would have a kink along the bisector; each
# disk gets the width min(1, gap / 2) = 0.25 instead (environments/README.md, "Close obstacles"),
# so the supports only touch on the bisector and V stays C^1. x = 0 starts: through the gap
# (axis), and on either side (behind the disks, where the single barrier's saddles are).
name: narrow_gap
description: "Two disks of radius 1 with a 0.5 gap (barrier width 1): a narrow passage, target beyond"
bounds: {lo: [-1, -4], hi: [9, 4]}
target: [8, 0]
obstacles:
  - {name: upper, type: circle, center: [4, 1.25], radius: 1}
  - {name: lower, type: circle, center: [4, -1.25], radius: 1}
starts:
  - {name: axis, position: [0, 0]}
  - {name: high, position: [0, 2]}
  - {name: low, position: [0, -2]}
controller:
  barrier_width: 1.0  # per disk: min(1, 0.5 / 2) = 0.25
