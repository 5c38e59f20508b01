# QA: a spot light (radius 15°, falloff 30°, tightness 5) on a plane and a sphere.
glint: 1
image: {resolution: [160, 120]}
camera: {position: [0, 4, 6], look_at: [0, 0, 0], fov: 45}
materials:
  floor: {type: povray, pigment: 0.8, ambient: 0, diffuse: 1}
  a: {type: povray, pigment: [0.3, 0.5, 0.9], ambient: 0, diffuse: 1}
shapes:
  - {type: plane, material: floor}
  - {type: sphere, center: [0.6, 0.5, 0], radius: 0.5, material: a}
lights: [{type: spot, position: [0, 5, 1], point_at: [0, 0, 0], radius: 15, falloff: 30, tightness: 5, intensity: 1.5}]
