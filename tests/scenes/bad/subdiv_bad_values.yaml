# Bad: a face index out of range, an absurd level, a negative and a NaN sharpness, a crease on
# a pair of vertices that is not an edge, an unknown scheme and boundary rule.
glint: 1
shapes:
  - type: mesh
    vertices: [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]]
    faces: [[0, 1, 2, 4]]
    subdivision: {scheme: catmull-clark, level: 12}
  - type: mesh
    vertices: [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]]
    faces: [[0, 1, 2, 3]]
    subdivision: {scheme: catmull-clark, level: 2}
    creases: [{edge: [0, 1], sharpness: -1}, {edge: [0, 2], sharpness: 2}]
    corners: [{vertex: 3, sharpness: .nan}]
  - type: mesh
    vertices: [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]]
    faces: [[0, 1, 2, 3]]
    subdivision: {scheme: doo-sabin, level: 1}
    boundary: sharp
