# QA: checkers on transformed shapes (an ellipsoid, a turned mesh, instances) stay in world space, and a checker with its own transform (issue 13 item 6).
glint: 1
image: {resolution: [160, 120]}
camera: {position: [0, 2.5, 6], look_at: [0, 0.6, 0], fov: 45}
integrator: {ambient: 1}
materials:
  floor: {type: povray, pigment: {type: checker, size: 0.5, color1: [0.9, 0.9, 0.8], color2: [0.2, 0.1, 0.1], transform: [{rotate: [0, 30, 0]}, {scale: [2, 1, 1]}, {translate: [0.3, 0, 0.1]}]}}
  ball: {type: povray, pigment: {type: checker, size: 0.3, color1: [0.9, 0.2, 0.2], color2: [0.2, 0.2, 0.9]}}
  cube: {type: povray, pigment: {type: checker, size: 0.25, color1: [0.2, 0.8, 0.2], color2: [0.9, 0.9, 0.2], transform: [{rotate: {axis: [1, 1, 0], angle: 40}}]}}
definitions:
  pebble: {type: sphere, radius: 0.4, material: ball}
shapes:
  - {type: plane, material: floor}
  - {type: sphere, center: [0, 0, 0], radius: 1, material: ball, transform: [{scale: [1.2, 0.7, 0.9]}, {rotate: [20, 40, 10]}, {translate: [-0.9, 0.8, 0]}]}
  - type: mesh
    material: cube
    vertices: [[-0.5, -0.5, -0.5], [0.5, -0.5, -0.5], [0.5, 0.5, -0.5], [-0.5, 0.5, -0.5], [-0.5, -0.5, 0.5], [0.5, -0.5, 0.5], [0.5, 0.5, 0.5], [-0.5, 0.5, 0.5]]
    faces: [[0, 3, 2, 1], [4, 5, 6, 7], [0, 1, 5, 4], [2, 3, 7, 6], [1, 2, 6, 5], [0, 4, 7, 3]]
    transform: [{scale: [1.4, 1, 0.8]}, {rotate: [0, 35, 15]}, {translate: [1.2, 0.7, 0.4]}]
  - {type: instance, of: pebble, transform: [{scale: 1.5}, {rotate: [0, 0, 30]}, {translate: [0.2, 0.6, 1.6]}]}
  - {type: instance, of: pebble, transform: [{scale: [1, 0.5, 1.5]}, {translate: [-1.8, 0.3, 1.8]}]}
lights: [{type: point, position: [3, 5, 4], intensity: 1}]
