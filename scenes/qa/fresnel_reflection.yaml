# QA: Fresnel-weighted reflection (reflection {0, 1 fresnel on}, ior 1.5) on an opaque sphere.
glint: 1
image: {resolution: [160, 120]}
camera: {position: [0, 1, 5], look_at: [0, 0.8, 0], fov: 40}
background: [0.6, 0.7, 0.9]
integrator: {ambient: 1}
materials:
  a: {type: povray, pigment: [0.1, 0.1, 0.3], reflection: 1, fresnel: true, ior: 1.5}
  floor: {type: povray, pigment: {type: checker, color1: 0.9, color2: 0.2}}
shapes:
  - {type: plane, material: floor}
  - {type: sphere, center: [0, 1, 0], radius: 1, material: a}
lights: [{type: point, position: [-3, 5, 4], intensity: 1}]
