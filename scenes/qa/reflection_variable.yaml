# QA: variable reflection (reflection {min, max falloff F metallic M exponent E}) and finish emission: four spheres, each one of the parameters, over a checker.
glint: 1
image: {resolution: [160, 120]}
camera: {position: [0, 1.6, 7], look_at: [0, 0.8, 0], fov: 50}
background: [0.6, 0.7, 0.9]
integrator: {ambient: 1}
materials:
  falloff: {type: povray, pigment: [0.2, 0.1, 0.1], reflection_min: 0.05, reflection: 0.9, reflection_falloff: 3}
  metallic: {type: povray, pigment: [0.9, 0.6, 0.2], reflection_min: 0.3, reflection: 0.8, reflection_metallic: 0.7}
  exponent: {type: povray, pigment: [0.1, 0.2, 0.1], reflection: 0.6, reflection_exponent: 2.5}
  glow: {type: povray, pigment: [0.1, 0.1, 0.4], emission: [0.3, 0.15, 0.05], diffuse: 0.4}
  floor: {type: povray, pigment: {type: checker, color1: 0.9, color2: 0.2}}
shapes:
  - {type: plane, material: floor}
  - {type: sphere, center: [-2.4, 0.8, 0], radius: 0.75, material: falloff}
  - {type: sphere, center: [-0.8, 0.8, 0], radius: 0.75, material: metallic}
  - {type: sphere, center: [0.8, 0.8, 0], radius: 0.75, material: exponent}
  - {type: sphere, center: [2.4, 0.8, 0], radius: 0.75, material: glow}
lights: [{type: point, position: [-3, 5, 4], intensity: 1}]
