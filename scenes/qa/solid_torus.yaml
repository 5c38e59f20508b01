# QA: analytic tori — one lying flat, one standing (seen through its hole), a thin one (minor/major = 0.05) and one stretched by a non-uniform scale.
glint: 1
image: {resolution: [160, 120]}
camera: {position: [1, 3.5, 6], look_at: [0, 0.6, 0], fov: 50}
integrator: {ambient: 1}
materials:
  floor: {type: povray, pigment: [0.8, 0.8, 0.7]}
  red: {type: povray, pigment: [0.9, 0.3, 0.2], phong: 0.6, phong_size: 40}
  blue: {type: povray, pigment: [0.3, 0.4, 0.9], specular: 0.5, roughness: 0.02}
  green: {type: povray, pigment: [0.3, 0.8, 0.3]}
  gold: {type: povray, pigment: [0.9, 0.7, 0.2]}
shapes:
  - {type: plane, normal: [0, 1, 0], material: floor}
  - {type: torus, major_radius: 0.7, minor_radius: 0.25, material: red, transform: [{translate: [-1.8, 0.25, -0.5]}]}
  - {type: torus, major_radius: 0.6, minor_radius: 0.2, material: blue, transform: [{rotate: [90, 0, 0]}, {rotate: [0, 20, 0]}, {translate: [0, 0.8, 0]}]}
  - {type: torus, major_radius: 0.8, minor_radius: 0.04, material: gold, transform: [{rotate: [60, 0, 0]}, {translate: [0, 1.2, 1.4]}]}
  - {type: torus, major_radius: 0.5, minor_radius: 0.2, material: green, transform: [{scale: [1.5, 1, 0.7]}, {rotate: [0, 30, 20]}, {translate: [1.9, 0.5, 0.6]}]}
lights: [{type: point, position: [3, 6, 4], intensity: 1}]
