# QA: three planes (floor, back wall, tilted side wall) meeting, lit by one light.
glint: 1
image: {resolution: [160, 120]}
camera: {position: [1, 2, 5], look_at: [0, 1, 0], fov: 50}
integrator: {ambient: 1}
materials:
  a: {type: povray, pigment: [0.8, 0.8, 0.7]}
  b: {type: povray, pigment: [0.6, 0.7, 0.9]}
  c: {type: povray, pigment: [0.9, 0.6, 0.6]}
shapes:
  - {type: plane, normal: [0, 1, 0], material: a}
  - {type: plane, point: [0, 0, -2], normal: [0, 0, 1], material: b}
  - {type: plane, point: [-2, 0, 0], normal: [1, 0.2, 0.1], material: c}
lights: [{type: point, position: [2, 4, 3], intensity: 1}]
