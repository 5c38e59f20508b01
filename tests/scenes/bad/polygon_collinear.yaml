# Bad: collinear polygon (all vertices on one line, zero area).
glint: 1
shapes:
  - type: polygon
    vertices: [[0, 0, 0], [1, 0, 0], [2, 0, 0]]
