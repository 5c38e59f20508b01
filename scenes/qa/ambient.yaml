# QA: ambient only (no lights): coloured finish ambient times a coloured ambient light.
glint: 1
image: {resolution: [160, 120]}
camera: {position: [0, 1, 5], look_at: [0, 0.5, 0], fov: 40}
integrator: {ambient: [0.8, 0.9, 1.0]}
materials:
  a: {type: povray, pigment: [0.9, 0.4, 0.2], ambient: [0.5, 0.3, 0.2]}
  floor: {type: povray, pigment: 0.7, ambient: 0.3}
shapes:
  - {type: plane, material: floor}
  - {type: sphere, center: [0, 1, 0], radius: 1, material: a}
