# QA: the solid checker pigment on a plane and on a sphere (POV-Ray's checker pattern).
glint: 1
image: {resolution: [160, 120]}
camera: {position: [0, 2, 5], look_at: [0, 0.5, 0], fov: 45}
integrator: {ambient: 1}
materials:
  floor: {type: povray, pigment: {type: checker, size: 0.7, color1: [0.9, 0.9, 0.8], color2: [0.2, 0.1, 0.1]}}
  ball: {type: povray, pigment: {type: checker, size: 0.3, color1: [0.9, 0.2, 0.2], color2: [0.2, 0.2, 0.9]}}
shapes:
  - {type: plane, material: floor}
  - {type: sphere, center: [0.3, 1, 0.2], radius: 1, material: ball}
lights: [{type: point, position: [3, 5, 4], intensity: 1}]
