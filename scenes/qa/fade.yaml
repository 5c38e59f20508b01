# QA: interior fade: fade_power 1, 2 and 1001 with coloured fade_color on three transmit spheres (ior 1).
glint: 1
image: {resolution: [160, 120]}
camera: {position: [0, 1, 6], look_at: [0, 1, 0], fov: 40}
background: 1
materials:
  p1: {type: povray, pigment: 1, transmit: 1, ambient: 0, diffuse: 0, fade_distance: 0.8, fade_power: 1, fade_color: [0.6, 0.2, 0.2]}
  p2: {type: povray, pigment: 1, transmit: 1, ambient: 0, diffuse: 0, fade_distance: 0.8, fade_power: 2, fade_color: [0.2, 0.6, 0.2]}
  p3: {type: povray, pigment: 1, transmit: 1, ambient: 0, diffuse: 0, fade_distance: 0.8, fade_power: 1001, fade_color: [0.2, 0.2, 0.6]}
shapes:
  - {type: sphere, center: [-2.1, 1, 0], radius: 0.9, material: p1}
  - {type: sphere, center: [0, 1, 0], radius: 0.9, material: p2}
  - {type: sphere, center: [2.1, 1, 0], radius: 0.9, material: p3}
