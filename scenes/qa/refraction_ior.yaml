# QA: refraction through transmit spheres of ior 1.1, 1.5 and 2.4 over a checker floor.
glint: 1
image: {resolution: [160, 120]}
camera: {position: [0, 1.5, 6], look_at: [0, 0.8, 0], fov: 40}
background: [0.4, 0.5, 0.7]
integrator: {ambient: 1, max_depth: 9}
materials:
  g1: {type: povray, pigment: 1, transmit: 0.95, ambient: 0, diffuse: 0, ior: 1.1}
  g2: {type: povray, pigment: 1, transmit: 0.95, ambient: 0, diffuse: 0, ior: 1.5}
  g3: {type: povray, pigment: 1, transmit: 0.95, ambient: 0, diffuse: 0, ior: 2.4}
  floor: {type: povray, pigment: {type: checker, size: 0.5, color1: 0.9, color2: 0.15}}
shapes:
  - {type: plane, material: floor}
  - {type: sphere, center: [-2.1, 1, 0], radius: 0.9, material: g1}
  - {type: sphere, center: [0, 1, 0], radius: 0.9, material: g2}
  - {type: sphere, center: [2.1, 1, 0], radius: 0.9, material: g3}
lights: [{type: point, position: [0, 6, 6], intensity: 1}]
