# QA: coloured shadows through filter and transmit spheres (f·C + t at each crossing).
glint: 1
image: {resolution: [160, 120]}
camera: {position: [0, 4, 6], look_at: [0, 0.5, 0], fov: 45}
materials:
  floor: {type: povray, pigment: 0.9, ambient: 0, diffuse: 1}
  red: {type: povray, pigment: [1, 0.2, 0.2], filter: 0.8, ambient: 0, diffuse: 0.2}
  clear: {type: povray, pigment: [0.2, 0.2, 1], transmit: 0.6, ambient: 0, diffuse: 0.3}
shapes:
  - {type: plane, material: floor}
  - {type: sphere, center: [-1, 1, 0], radius: 0.8, material: red}
  - {type: sphere, center: [1, 1, 0], radius: 0.8, material: clear}
lights: [{type: point, position: [0, 6, 2], intensity: 1}]
