# Bad: a NaN texture coordinate and a zero normal.
glint: 1
shapes:
  - type: mesh
    vertices: [[0, 0, 0], [1, 0, 0], [0, 1, 0]]
    triangles: [[0, 1, 2]]
    normals: [[0, 0, 1], [0, 0, 0], [0, 0, 1]]
    uvs: [[0, 0], [1, .nan], [0, 1]]
