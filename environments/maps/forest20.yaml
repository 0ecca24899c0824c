# A forest of 22 small disks between the starts on x = 0 and the target at (10, 0). The layout
# was drawn once (a jittered hexagonal grid relaxed by seeded random moves, seed 20) and pasted
# here as literals, so it never changes: radii 0.2 - 0.35, every disk inside [1, 9] x [-4, 4],
# at least 1.2 between any two disk boundaries, so barrier supports of width 0.5 never meet
# (tests/test_environment_loader.cpp checks it).
name: forest20
description: "22-disk forest in [1, 9] x [-4, 4], boundary gaps >= 1.2, target (10, 0)"
bounds: {lo: [-1, -5], hi: [11, 5]}
target: [10, 0]
obstacles:
  - {name: tree00, type: circle, center: [1.322, 3.384], radius: 0.223}
  - {name: tree01, type: circle, center: [1.4, 0.151], radius: 0.203}
  - {name: tree02, type: circle, center: [1.406, -3.412], radius: 0.219}
  - {name: tree03, type: circle, center: [1.729, -1.482], radius: 0.211}
  - {name: tree04, type: circle, center: [2.022, 1.732], radius: 0.213}
  - {name: tree05, type: circle, center: [3.088, 3.664], radius: 0.277}
  - {name: tree06, type: circle, center: [3.09, -3.742], radius: 0.244}
  - {name: tree07, type: circle, center: [3.194, -0.357], radius: 0.212}
  - {name: tree08, type: circle, center: [3.818, 1.848], radius: 0.2}
  - {name: tree09, type: circle, center: [3.858, -2.004], radius: 0.235}
  - {name: tree10, type: circle, center: [4.859, 3.511], radius: 0.2}
  - {name: tree11, type: circle, center: [5.042, -0.491], radius: 0.204}
  - {name: tree12, type: circle, center: [5.421, -3.488], radius: 0.234}
  - {name: tree13, type: circle, center: [6.337, 1.876], radius: 0.318}
  - {name: tree14, type: circle, center: [6.501, -1.978], radius: 0.246}
  - {name: tree15, type: circle, center: [6.759, -0.034], radius: 0.273}
  - {name: tree16, type: circle, center: [6.866, 3.693], radius: 0.234}
  - {name: tree17, type: circle, center: [7.425, -3.736], radius: 0.2}
  - {name: tree18, type: circle, center: [8.625, 1.388], radius: 0.28}
  - {name: tree19, type: circle, center: [8.652, -2.51], radius: 0.276}
  - {name: tree20, type: circle, center: [8.672, -0.579], radius: 0.3}
  - {name: tree21, type: circle, center: [8.686, 3.448], radius: 0.221}
starts:
  - {name: w_m3, position: [0, -3]}
  - {name: w_m15, position: [0, -1.5]}
  - {name: w_0, position: [0, 0]}
  - {name: w_p15, position: [0, 1.5]}
  - {name: w_p3, position: [0, 3]}
start_regions:
  - {name: west_edge, lo: [-0.5, -4], hi: [0, 4], count: 20}
controller:
  barrier_width: 0.5
