# Bad: two normals for a mesh of three vertices.
glint: 1
shapes:
  - type: mesh
    vertices: [[0, 0, 0], [1, 0, 0], [0, 1, 0]]
    triangles: [[0, 1, 2]]
    normals: [[0, 0, 1], [0, 0, 1]]
