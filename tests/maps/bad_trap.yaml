# Deliberately bad for the hybrid two-region construction: a cup opening away from the target.
# A vehicle inside the cup is pulled towards the target, into the cup's bottom, and the barrier
# holds it there: the single-barrier V has a local minimum inside, not a saddle. Blocking wedges
# remove saddles, not minima, so `hybridbench check-env` refuses the hybrid controller here
# (exit 3) and names the minimum. The map itself is valid (single-barrier runs; it gets trapped).
name: bad_trap
description: "A U-shaped obstacle opening away from the target: a local minimum of V inside"
bounds: {lo: [-1, -2], hi: [5, 2]}
target: [4, 0]
obstacles:
  - name: cup
    type: polygon
    vertices: [[1.6, -0.9], [2.6, -0.9], [2.6, 0.9], [1.6, 0.9], [1.6, 0.6], [2.3, 0.6],
               [2.3, -0.6], [1.6, -0.6]]
starts:
  - {name: inside, position: [1.9, 0.1]}
  - {name: outside, position: [0, 1.5]}
controller:
  barrier_width: 0.5
