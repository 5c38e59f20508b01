# Bad: degenerate solids, every one reported.
glint: 1
shapes:
  - {type: box, corner1: [0, 0, 0], corner2: [1, 0, 1]}
  - {type: cylinder, base: [1, 2, 3], cap: [1, 2, 3], radius: 1}
  - {type: cylinder, base: [0, 0, 0], cap: [0, 1, 0], radius: 0}
  - {type: cone, base: [0, 0, 0], base_radius: 0, cap: [0, 1, 0], cap_radius: 0}
  - {type: cone, base: [0, 0, 0], base_radius: -1, cap: [0, 1, 0], cap_radius: 1, open: 1}
  - {type: disc, center: [0, 0, 0], normal: [0, 0, 0], radius: 1, hole_radius: 1}
  - {type: torus, major_radius: 1, minor_radius: 1}
  - {type: torus, minor_radius: 0.5}
  - {type: box, corner1: [0, 0, 0], corner2: [1, 1, 2e15]}
