# QA: closed meshes inside csg (POV-Ray's mesh with inside_vector): a turned cube mesh minus a
# sphere, shown through the hole, an octahedron mesh cut by a box, and a glass merge of an
# octahedron mesh and a sphere that refracts as one object (no inner surfaces).
glint: 1
image: {resolution: [160, 120]}
camera: {position: [0, 2.2, 7], look_at: [0, 0.7, 0], fov: 40}
background: [0.4, 0.5, 0.7]
integrator: {ambient: 1, max_depth: 9}
materials:
  red: {type: povray, pigment: [0.9, 0.2, 0.1], ambient: 0.1, diffuse: 0.7, phong: 0.4}
  green: {type: povray, pigment: [0.2, 0.8, 0.3], ambient: 0.1, diffuse: 0.7}
  glass: {type: povray, pigment: 1, transmit: 0.9, ambient: 0, diffuse: 0, ior: 1.5}
  floor: {type: povray, pigment: {type: checker, size: 0.5, color1: 0.9, color2: 0.15}}
shapes:
  - {type: plane, material: floor}
  - type: csg
    operation: difference
    material: red
    transform: [{rotate: [20, 35, 0]}, {translate: [-2.1, 1.1, 0]}]
    children:
      - type: mesh
        inside_vector: [0.3, 0.5, 1]
        vertices: [[-0.8, -0.8, -0.8], [0.8, -0.8, -0.8], [-0.8, 0.8, -0.8], [0.8, 0.8, -0.8],
                   [-0.8, -0.8, 0.8], [0.8, -0.8, 0.8], [-0.8, 0.8, 0.8], [0.8, 0.8, 0.8]]
        triangles: [[0, 4, 6], [0, 6, 2], [1, 3, 7], [1, 7, 5], [0, 1, 5], [0, 5, 4],
                    [2, 6, 7], [2, 7, 3], [0, 2, 3], [0, 3, 1], [4, 5, 7], [4, 7, 6]]
      - {type: sphere, center: [0.3, 0.3, 0.8], radius: 0.75, material: green}
  - type: csg
    operation: intersection
    material: green
    transform: [{rotate: [0, 25, 0]}, {translate: [0, 1.0, -0.5]}]
    children:
      - type: mesh
        vertices: [[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]]
        triangles: [[0, 2, 4], [2, 1, 4], [1, 3, 4], [3, 0, 4], [2, 0, 5], [1, 2, 5], [3, 1, 5],
                    [0, 3, 5]]
      - {type: box, corner1: [-0.7, -0.7, -0.7], corner2: [0.7, 0.7, 0.7], material: red}
  - type: csg
    operation: merge
    material: glass
    transform: [{translate: [2.0, 1.0, 0.3]}]
    children:
      - type: mesh
        vertices: [[0.9, 0, 0], [-0.9, 0, 0], [0, 0.9, 0], [0, -0.9, 0], [0, 0, 0.9], [0, 0, -0.9]]
        triangles: [[0, 2, 4], [2, 1, 4], [1, 3, 4], [3, 0, 4], [2, 0, 5], [1, 2, 5], [3, 1, 5],
                    [0, 3, 5]]
      - {type: sphere, center: [0, 0.55, 0], radius: 0.5}
lights: [{type: point, position: [2, 6, 6], intensity: 1}]
