# QA: POV-Ray's default finish (ambient 0.1 × ambient light 1, diffuse 0.6) on a sphere and a
# plane under one point light: the diffuse and ambient terms.
glint: 1
image: {resolution: [160, 120]}
camera: {position: [0, 1.5, 5], look_at: [0, 0.7, 0], fov: 40}
background: [0.1, 0.1, 0.15]
integrator: {ambient: 1}
materials:
  ball: {type: povray, pigment: [0.8, 0.3, 0.2]}
  floor: {type: povray, pigment: [0.6, 0.6, 0.6]}
shapes:
  - {type: sphere, center: [0, 1, 0], radius: 1, material: ball}
  - {type: plane, normal: [0, 1, 0], material: floor}
lights:
  - {type: point, position: [3, 5, 4], intensity: 1}
