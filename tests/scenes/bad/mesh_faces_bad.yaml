# Bad: a non-planar quad face without subdivision (it cannot be ear-clipped as a polygon), and a
# subdivision cage with a NaN vertex.
glint: 1
shapes:
  - type: mesh
    vertices: [[0, 0, 0], [1, 0, 0], [1, 1, 1], [0, 1, 0]]
    faces: [[0, 1, 2, 3]]
  - type: mesh
    vertices: [[0, 0, 0], [1, 0, 0], [1, .nan, 0], [0, 1, 0]]
    faces: [[0, 1, 2, 3]]
    subdivision: {level: 2}
