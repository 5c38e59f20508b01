# QA: POV-Ray's spherical camera (scene-format.md "Angular cameras") over a ring of spheres, a floor
# and a sky, with the camera vectors (right 4/3 for the 4:3 image).
glint: 1
image: {resolution: [160, 120]}
camera: {type: spherical, angle: 270, vertical_angle: 120, position: [0, 1.2, 0], direction: [0, 0, -1], right: [1.3333333333333333, 0, 0], up: [0, 1, 0]}
background: [0.4, 0.55, 0.8]
integrator: {ambient: 1}
materials:
  a: {type: povray, pigment: [0.9, 0.5, 0.2], diffuse: 0.8, ambient: 0.1, phong: 0.5}
  b: {type: povray, pigment: [0.2, 0.6, 0.9], diffuse: 0.8, ambient: 0.1}
  floor: {type: povray, pigment: {type: checker, size: 1, color1: 0.9, color2: 0.3}}
shapes:
  - {type: plane, material: floor}
  - {type: sphere, center: [0, 0.7, -4], radius: 0.7, material: a}
  - {type: sphere, center: [3, 0.7, -3], radius: 0.7, material: b}
  - {type: sphere, center: [-3, 0.7, -3], radius: 0.7, material: b}
  - {type: sphere, center: [4, 0.7, 0], radius: 0.7, material: a}
  - {type: sphere, center: [-4, 0.7, 0], radius: 0.7, material: a}
  - {type: sphere, center: [2.5, 0.7, 3], radius: 0.7, material: b}
  - {type: sphere, center: [-2.5, 0.7, 3], radius: 0.7, material: b}
lights: [{type: point, position: [3, 8, 2], intensity: 1}]
