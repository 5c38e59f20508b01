# QA: interreflection between two facing mirrors up to max_trace_level 8 (max_depth 7), adc_bailout 0.
glint: 1
image: {resolution: [160, 120]}
camera: {position: [0.8, 1.2, 1.5], look_at: [-0.3, 1, -2], fov: 60}
background: [0.1, 0.1, 0.2]
integrator: {ambient: 1, max_depth: 7, adc_bailout: 0}
materials:
  mirror: {type: povray, pigment: 0, ambient: 0, diffuse: 0, reflection: 0.9}
  red: {type: povray, pigment: [0.9, 0.2, 0.1], phong: 0.5}
  floor: {type: povray, pigment: {type: checker, size: 0.5, color1: 0.8, color2: 0.2}}
shapes:
  - {type: plane, material: floor}
  - {type: polygon, material: mirror, vertices: [[-3, 0, -2], [3, 0, -2], [3, 3, -2], [-3, 3, -2]]}
  - {type: polygon, material: mirror, vertices: [[-3, 0, 2], [-3, 3, 2], [3, 3, 2], [3, 0, 2]]}
  - {type: sphere, center: [0, 0.6, 0], radius: 0.6, material: red}
lights: [{type: point, position: [0, 2.8, 0.5], intensity: 1}]
