# The set-up of Sanfelice's group's hysteresis-based RL work (ACC 2022): one large disk between
# the starts on the left edge and the goal on the right edge. Starts on the symmetry axis and
# just off it are the ones where a small alternating noise decides the side.
name: hysteresis_rl
description: "Hysteresis-based RL set-up: disk (1.5, 0) radius 0.75, goal (3, 0), box [0, 3] x [-1.5, 1.5]"
bounds: {lo: [0, -1.5], hi: [3, 1.5]}
target: [3, 0]
obstacles:
  - {name: disk, type: circle, center: [1.5, 0], radius: 0.75}
starts:
  - {name: s0, position: [0, 0]}
  - {name: s_up06, position: [0, 0.06]}
  - {name: s_dn06, position: [0, -0.06]}
  - {name: s_up15, position: [0, 0.15]}
  - {name: s_dn15, position: [0, -0.15]}
controller:
  barrier_width: 0.5
