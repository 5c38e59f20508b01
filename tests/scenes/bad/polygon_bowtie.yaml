# Bad: self-intersecting polygon (a symmetric bow-tie whose two lobes have equal area).
glint: 1
shapes:
  - type: polygon
    vertices: [[0, 0, 0], [1, 1, 0], [1, 0, 0], [0, 1, 0]]
