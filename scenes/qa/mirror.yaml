# QA: a constant 0.8 mirror sphere reflecting a checker floor and a red sphere.
glint: 1
image: {resolution: [160, 120]}
camera: {position: [0, 1.5, 5], look_at: [0, 0.8, 0], fov: 45}
background: [0.3, 0.4, 0.6]
integrator: {ambient: 1}
materials:
  mirror: {type: povray, pigment: 0, ambient: 0, diffuse: 0, reflection: 0.8}
  red: {type: povray, pigment: [0.9, 0.1, 0.1]}
  floor: {type: povray, pigment: {type: checker, color1: 0.9, color2: 0.1}}
shapes:
  - {type: plane, material: floor}
  - {type: sphere, center: [0, 1, 0], radius: 1, material: mirror}
  - {type: sphere, center: [2, 0.5, 1.5], radius: 0.5, material: red}
lights: [{type: point, position: [3, 5, 5], intensity: 1}]
