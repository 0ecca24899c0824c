# Deliberately bad: two disks 0.3 apart (boundary to boundary), so their barrier supports of
# width 0.5 overlap. The file is well formed and loads; the multi-obstacle construction, which
# needs disjoint supports, must refuse it. Kept as a test fixture for that refusal.
name: bad_overlap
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
