# QA: analytic boxes — axis-aligned, rotated, and non-uniformly scaled and sheared — on a floor, casting shadows on each other.
glint: 1
image: {resolution: [160, 120]}
camera: {position: [2, 3, 6], look_at: [0, 0.6, 0], fov: 50}
integrator: {ambient: 1}
materials:
  floor: {type: povray, pigment: [0.8, 0.8, 0.7]}
  red: {type: povray, pigment: [0.9, 0.3, 0.2], phong: 0.6, phong_size: 40}
  blue: {type: povray, pigment: [0.3, 0.4, 0.9], specular: 0.5, roughness: 0.02}
  green: {type: povray, pigment: [0.3, 0.8, 0.3]}
shapes:
  - {type: plane, normal: [0, 1, 0], material: floor}
  - {type: box, corner1: [-2.5, 0, -1], corner2: [-1.5, 1, 0], material: red}
  - {type: box, corner1: [-0.5, 0, -0.5], corner2: [0.5, 1.5, 0.5], material: blue, transform: [{rotate: [0, 35, 0]}]}
  - type: box
    corner1: [-0.5, -0.5, -0.5]
    corner2: [0.5, 0.5, 0.5]
    material: green
    transform: [{scale: [1.5, 0.4, 0.8]}, {matrix: [[1, 0.4, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]}, {rotate: [0, -20, 10]}, {translate: [1.8, 0.6, 0.8]}]
lights: [{type: point, position: [3, 6, 4], intensity: 1}]
