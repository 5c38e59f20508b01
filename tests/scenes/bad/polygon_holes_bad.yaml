# Bad: polygons with holes (docs/scene-format.md "polygon"), every problem reported.
glint: 1
shapes:
  - {type: polygon, vertices: [[0, 0, 0], [4, 0, 0], [4, 4, 0], [0, 4, 0]], holes: [[1, 1, 0]]}
  - {type: polygon, vertices: [[0, 0, 0], [4, 0, 0], [4, 4, 0], [0, 4, 0]], holes: [[[1, 1, 0], [2, 1, 0]]]}
  - {type: polygon, vertices: [[0, 0, 0], [4, 0, 0], [4, 4, 0], [0, 4, 0]], holes: [[[3, 1, 0], [5, 1, 0], [5, 2, 0], [3, 2, 0]]]}
  - {type: polygon, vertices: [[0, 0, 0], [4, 0, 0], [4, 4, 0], [0, 4, 0]], holes: [[[1, 1, 0], [2, 1, 0], [2, 2, 0]], [[1.2, 1.1, 0], [1.9, 1.1, 0], [1.9, 1.8, 0]]]}
  - {type: polygon, vertices: [[0, 0, 0], [4, 0, 0], [4, 4, 0], [0, 4, 0]], holes: {a: 1}}
  - {type: polygon, vertices: [[0, 0, 0], [4, 0, 0], [4, 4, 0], [0, 4, 0]], holes: [[[1, 1, 0], [2, 1, 0], [2, nan, 0]]]}
