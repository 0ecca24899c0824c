# Deliberately bad for the hybrid construction: a box with a V-shaped notch that opens away from
# the target. A vehicle in the notch is pulled towards the target, into the notch's apex, and the
# barriers of the two notch walls hold it on the notch's axis, where the nearest wall changes:
# a kink valley of V, with no point where grad V vanishes (the critical-point search cannot see
# it). The trap search of `hybridbench check-env` finds it by simulation and refuses the hybrid
# controller with the trap's position (tests/test_trap_search.cpp).
name: notch_trap
description: "A box with a notch facing away from the target: a kink-valley trap in the notch"
bounds: {lo: [-1, -2], hi: [5, 2]}
target: [4, 0]
obstacles:
  - name: notched
    type: polygon
    vertices: [[1.5, -1], [3, -1], [3, 1], [1.5, 1], [2.2, 0]]
starts:
  - {name: inside, position: [1.8, 0.05]}
  - {name: outside, position: [0, 1.5]}
controller:
  barrier_width: 0.5
