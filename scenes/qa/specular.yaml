# QA: Blinn specular (exponent 1/roughness) and a metallic highlight tinted by the pigment.
glint: 1
image: {resolution: [160, 120]}
camera: {position: [0, 0, 5], look_at: [0, 0, 0], fov: 40}
integrator: {ambient: 1}
materials:
  a: {type: povray, pigment: [0.2, 0.5, 0.2], specular: 0.7, roughness: 0.02}
  b: {type: povray, pigment: [0.9, 0.6, 0.1], specular: 0.9, roughness: 0.05, metallic: 0.8}
shapes:
  - {type: sphere, center: [-1.1, 0, 0], radius: 1, material: a}
  - {type: sphere, center: [1.1, 0, 0], radius: 1, material: b}
lights: [{type: point, position: [3, 4, 6], intensity: 1}]
