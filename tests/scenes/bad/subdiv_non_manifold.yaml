# Bad: three faces share the edge (0, 1); a fourth face repeats a vertex.
glint: 1
shapes:
  - type: mesh
    vertices: [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1], [0, -1, 0]]
    faces: [[0, 1, 2], [1, 0, 3], [0, 1, 4]]
    subdivision: {scheme: catmull-clark, level: 2}
  - type: mesh
    vertices: [[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0]]
    faces: [[0, 1, 1, 3, 2]]
    subdivision: {scheme: catmull-clark, level: 1}
