# QA: a triangle mesh (a pyramid) with a flat-shaded look and its shadow.
glint: 1
image: {resolution: [160, 120]}
camera: {position: [3, 2.5, 4], look_at: [0, 0.6, 0], fov: 40}
integrator: {ambient: 1}
materials:
  a: {type: povray, pigment: [0.8, 0.7, 0.3], specular: 0.4}
  floor: {type: povray, pigment: 0.7}
shapes:
  - {type: plane, material: floor}
  - type: mesh
    material: a
    vertices: [[-1, 0, -1], [1, 0, -1], [1, 0, 1], [-1, 0, 1], [0, 1.5, 0]]
    triangles: [[0, 1, 4], [1, 2, 4], [2, 3, 4], [3, 0, 4], [0, 2, 1], [0, 3, 2]]
lights: [{type: point, position: [4, 6, 2], intensity: 1}]
