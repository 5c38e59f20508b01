glint: 1
materials: {red: {type: hall, color: [1, 0, 0]}}
shapes:
  - type: csg
    operation: subtract
    children:
      - {type: sphere, material: red}
      - {type: mesh, vertices: [[0, 0, 0], [1, 0, 0], [0, 1, 0]], triangles: [[0, 1, 2]]}
      - {type: csg, operation: merge}
      - {type: csg, operation: union, children: [], inverse: 1}
      - {type: csg, operation: union, children: [{type: sphere}], bounded_by: [{type: sphere}]}
      - {type: polygon, vertices: [[0, 0, 0], [1, 0, 0], [0, 1, 0]]}
      - {type: mesh, vertices: [[0, 0, 0], [1, 0, 0], [0, 1, 0]], triangles: [[0, 1, 2]], inside_vector: [0, 0, 0]}
  - {type: mesh, vertices: [[0, 0, 0], [1, 0, 0], [0, 1, 0]], triangles: [[0, 1, 2]], inside_vector: [1, 0, 0]}
  - type: csg
    operation: merge
    children:
      - {type: mesh, vertices: [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], triangles: [[0, 2, 1], [0, 1, 3], [1, 2, 3], [0, 3, 2]], normals: [[0, 0, 1], [0, 0, 1], [0, 0, 1], [0, 0, 1]]}
      - {type: mesh, vertices: [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], triangles: [[0, 2, 1], [0, 1, 3], [1, 2, 3], [0, 3, 2]], subdivision: {level: 1}}
      - {type: mesh, vertices: [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], triangles: [[0, 2, 1], [0, 1, 3], [1, 2, 3], [0, 3, 2]]}
