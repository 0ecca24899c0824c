# A disk centred at [1e200, 0] crashed check-env and run (SIGSEGV in FCL's
# HierarchyTree::bottomup). Now refused: coordinates must lie in [-1e6, 1e6] m.
name: m
bounds: {lo: [-1, -1.5], hi: [4, 1.5]}
target: [3, 0]
obstacles:
  - {name: d, type: circle, center: [1e200, 0], radius: 0.1}
