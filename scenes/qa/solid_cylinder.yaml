# QA: analytic cylinders — capped upright, open and tilted (its inside seen through the open end), and one squashed to an elliptic section.
glint: 1
image: {resolution: [160, 120]}
camera: {position: [1, 3.5, 6], look_at: [0, 0.7, 0], fov: 50}
integrator: {ambient: 1}
materials:
  floor: {type: povray, pigment: [0.8, 0.8, 0.7]}
  red: {type: povray, pigment: [0.9, 0.3, 0.2], phong: 0.6, phong_size: 40}
  blue: {type: povray, pigment: [0.3, 0.4, 0.9], specular: 0.5, roughness: 0.02}
  green: {type: povray, pigment: [0.3, 0.8, 0.3]}
shapes:
  - {type: plane, normal: [0, 1, 0], material: floor}
  - {type: cylinder, base: [-2, 0, -0.5], cap: [-2, 1.6, -0.5], radius: 0.6, material: red}
  - {type: cylinder, base: [-0.4, 0.5, 0.5], cap: [0.6, 1.4, -1], radius: 0.45, open: true, material: blue}
  - {type: cylinder, base: [0, 0, 0], cap: [0, 0.8, 0], radius: 0.5, material: green, transform: [{scale: [1.6, 1, 0.6]}, {rotate: [0, 30, 0]}, {translate: [1.9, 0, 0.8]}]}
lights: [{type: point, position: [3, 6, 4], intensity: 1}]
