# QA: camera orientation: looking down diagonally with a tilted up vector.
glint: 1
image: {resolution: [160, 120]}
camera: {position: [4, 4, 3], look_at: [0, 0, 0], up: [0.3, 1, 0], fov: 45}
integrator: {ambient: 1}
materials:
  a: {type: povray, pigment: [0.9, 0.2, 0.2]}
  b: {type: povray, pigment: [0.2, 0.9, 0.2]}
  floor: {type: povray, pigment: {type: checker, color1: 0.8, color2: 0.2}}
shapes:
  - {type: plane, material: floor}
  - {type: sphere, center: [1, 0.5, 0], radius: 0.5, material: a}
  - {type: sphere, center: [-1, 0.7, -1], radius: 0.7, material: b}
lights: [{type: point, position: [2, 6, 4], intensity: 1}]
