# QA: perspective camera with a wide (90°) vertical field of view over a grid of spheres.
glint: 1
image: {resolution: [160, 120]}
camera: {position: [0, 2, 6], look_at: [0, 0.5, 0], fov: 90}
integrator: {ambient: 1}
materials:
  a: {type: povray, pigment: [0.9, 0.5, 0.2], diffuse: 0.8, ambient: 0.1}
  floor: {type: povray, pigment: 0.5}
shapes:
  - {type: plane, material: floor}
  - {type: sphere, center: [-2, 0.5, 0], radius: 0.5, material: a}
  - {type: sphere, center: [0, 0.5, 0], radius: 0.5, material: a}
  - {type: sphere, center: [2, 0.5, 0], radius: 0.5, material: a}
  - {type: sphere, center: [-1, 0.5, -2], radius: 0.5, material: a}
  - {type: sphere, center: [1, 0.5, -2], radius: 0.5, material: a}
lights: [{type: point, position: [4, 6, 5], intensity: 1}]
