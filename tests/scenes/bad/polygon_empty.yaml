# Bad: a polygon with no vertices.
glint: 1
shapes:
  - {type: polygon, vertices: []}
