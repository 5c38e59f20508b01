# QA: a parallel (directional) light with a hard shadow.
glint: 1
image: {resolution: [160, 120]}
camera: {position: [0, 3, 6], look_at: [0, 0.5, 0], fov: 45}
materials:
  floor: {type: povray, pigment: 0.8, ambient: 0, diffuse: 1}
  a: {type: povray, pigment: [0.9, 0.3, 0.3], ambient: 0, diffuse: 1}
shapes:
  - {type: plane, material: floor}
  - {type: sphere, center: [0, 1, 0], radius: 1, material: a}
lights: [{type: directional, direction: [-1, -2, -0.5], intensity: 1}]
