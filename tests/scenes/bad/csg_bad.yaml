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
