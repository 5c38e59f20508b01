# QA: instancing: one sphere-and-mesh group placed four times with rotation and scale.
glint: 1
image: {resolution: [160, 120]}
camera: {position: [0, 4, 7], look_at: [0, 0.5, 0], fov: 45}
integrator: {ambient: 1}
materials:
  a: {type: povray, pigment: [0.9, 0.4, 0.2], phong: 0.6}
  b: {type: povray, pigment: [0.2, 0.5, 0.9]}
  floor: {type: povray, pigment: 0.6}
definitions:
  thing:
    type: group
    shapes:
      - {type: sphere, center: [0, 0.5, 0], radius: 0.5, material: a}
      - {type: mesh, material: b, vertices: [[-0.6, 0, 0.6], [0.6, 0, 0.6], [0, 1.2, 0.6]], triangles: [[0, 1, 2]]}
shapes:
  - {type: plane, material: floor}
  - {type: instance, of: thing, transform: [{translate: [-2, 0, 0]}]}
  - {type: instance, of: thing, transform: [{rotate: [0, 45, 0]}, {translate: [0, 0, 0]}]}
  - {type: instance, of: thing, transform: [{scale: 1.5}, {rotate: [0, -30, 0]}, {translate: [2, 0, -1]}]}
  - {type: instance, of: thing, transform: [{scale: 0.6}, {translate: [0.5, 0, 2]}]}
lights: [{type: point, position: [3, 6, 4], intensity: 1}]
