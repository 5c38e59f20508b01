# QA: phong highlights on the mirrored view ray (phong 0.8, phong_size 30) on two spheres.
glint: 1
image: {resolution: [160, 120]}
camera: {position: [0, 0, 5], look_at: [0, 0, 0], fov: 40}
integrator: {ambient: 1}
materials:
  a: {type: povray, pigment: [0.7, 0.1, 0.1], phong: 0.8, phong_size: 30}
  b: {type: povray, pigment: [0.1, 0.1, 0.7], phong: 1, phong_size: 200}
shapes:
  - {type: sphere, center: [-1.1, 0, 0], radius: 1, material: a}
  - {type: sphere, center: [1.1, 0, 0], radius: 1, material: b}
lights: [{type: point, position: [-3, 4, 6], intensity: 1}]
