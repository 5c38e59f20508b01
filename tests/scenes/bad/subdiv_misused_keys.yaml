# Bad: loop on a quad cage, creases without subdivision, both faces and triangles, normals on a
# subdivided mesh, and a subdivision with both a level and adaptive.
glint: 1
shapes:
  - type: mesh
    vertices: [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]]
    faces: [[0, 1, 2, 3]]
    subdivision: {scheme: loop, level: 1}
  - type: mesh
    vertices: [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]]
    faces: [[0, 1, 2, 3]]
    creases: [{edge: [0, 1], sharpness: 10}]
  - type: mesh
    vertices: [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]]
    faces: [[0, 1, 2, 3]]
    triangles: [[0, 1, 2]]
  - type: mesh
    vertices: [[0, 0, 0], [1, 0, 0], [0, 1, 0]]
    triangles: [[0, 1, 2]]
    normals: [[0, 0, 1], [0, 0, 1], [0, 0, 1]]
    subdivision: {level: 1, adaptive: {pixel_tolerance: 1}}
