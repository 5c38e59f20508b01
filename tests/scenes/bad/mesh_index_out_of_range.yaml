# Bad: mesh triangle index 3 is out of range (the mesh has 3 vertices).
glint: 1
shapes:
  - type: mesh
    vertices: [[0, 0, 0], [1, 0, 0], [0, 1, 0]]
    triangles: [[0, 1, 3]]
