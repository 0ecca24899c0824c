# Example 5.2 of Sanfelice et al.: steer x' = u from the left of a small disk to the target at
# (3, 0). The paper's starts x0_0, x0_1 (reach the target without noise), x0_2 (near the saddle
# point of V, held there by adversarial noise), x0_4 and x0_5 (Figure 5, hybrid controller).
name: paper_ex52
description: "Sanfelice et al., Example 5.2: target (3, 0), disk at (1, 0) of radius 1/(20 sqrt 2)"
bounds: {lo: [-1, -1.5], hi: [4, 1.5]}
target: [3, 0]
vehicle_radius: 0.0
obstacles:
  - {name: disk, type: circle, center: [1, 0], radius: 0.035355339059327376}  # 1/(20 sqrt 2)
starts:
  - {name: x0_0, position: [0, -0.01]}
  - {name: x0_1, position: [0.1, 0.05]}
  - {name: x0_2, position: [0.824, 0.1]}
  - {name: x0_4, position: [0, 0.2]}
  - {name: x0_5, position: [0.2, 0]}
controller:
  barrier_width: 1.0  # B(z) = (z - 1)^2 ln(1/z) on [0, 1]
  mu: 1.1             # Figure 5
  lambda: 0.09
  gamma: 0.5
