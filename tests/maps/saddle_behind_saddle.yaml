# Two disks in line with the target: the stable manifold of the near disk's single-barrier
# saddle runs out along the axis to the far disk, where its points are nearer the far disk's own
# saddle than the near one's. A trial started there meets the near saddle's decision boundary,
# not the one nearest its start.
name: saddle_behind_saddle
description: "Disks at (2, 0) and (4.5, 0.9), target at the origin: one saddle's manifold runs past the other"
bounds: {lo: [-1, -2], hi: [7, 3]}
target: [0, 0]
obstacles:
  - {name: near, type: circle, center: [2, 0], radius: 0.3}
  - {name: far, type: circle, center: [4.5, 0.9], radius: 0.3}
starts:
  - {name: s0, position: [6, 0]}
controller:
  barrier_width: 0.5
