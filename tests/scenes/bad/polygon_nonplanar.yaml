# Bad: non-planar polygon (the last vertex is lifted out of the plane).
glint: 1
shapes:
  - type: polygon
    vertices: [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0.5]]
