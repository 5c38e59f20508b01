# Bad: self-intersecting polygon (an uneven bow-tie: edge 0 crosses edge 2).
glint: 1
shapes:
  - type: polygon
    vertices: [[0, 0, 0], [2, 2, 0], [2, 0, 0], [0, 1, 0]]
