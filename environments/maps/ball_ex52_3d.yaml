# Example 5.2 of Sanfelice et al. lifted to R^3: steer x' = u from the left of a small ball to the
# target at (3, 0, 0). The single barrier's saddle lies behind the ball on the x axis; its stable
# manifold is now a curve (the axis) and the unstable directions a plane, so x0_2 and x0_2z
# (near the saddle, off the axis in y and in z) are the starts noise can hold there.
name: ball_ex52_3d
description: "Example 5.2 in 3-D: target (3, 0, 0), ball at (1, 0, 0) of radius 1/(20 sqrt 2)"
dimension: 3
bounds: {lo: [-1, -1.5, -1.5], hi: [4, 1.5, 1.5]}
target: [3, 0, 0]
vehicle_radius: 0.0
obstacles:
  - {name: ball, type: sphere, center: [1, 0, 0], radius: 0.035355339059327376}  # 1/(20 sqrt 2)
starts:
  - {name: x0_0, position: [0, -0.01, 0]}
  - {name: x0_1, position: [0.1, 0.05, 0.02]}
  - {name: x0_2, position: [0.824, 0.1, 0]}
  - {name: x0_2z, position: [0.824, 0, 0.1]}
  - {name: x0_4, position: [0, 0.2, 0]}
  - {name: x0_5, position: [0.2, 0, 0]}
controller:
  barrier_width: 1.0  # B(z) = (z - 1)^2 ln(1/z) on [0, 1]
  mu: 1.1
  lambda: 0.09
  gamma: 0.5
