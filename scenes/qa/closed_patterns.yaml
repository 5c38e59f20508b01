# QA: the closed-form patterns planar, spherical, cylindrical and boxed with colour maps, a pigment map, wave forms, frequency, phase and their own transforms.
glint: 1
image: {resolution: [200, 150]}
camera: {position: [0, 3.2, 7], look_at: [0, 0.7, 0], fov: 45}
integrator: {ambient: 1}
materials:
  floor: {type: povray, pigment: {type: planar, color_map: [[0, [0.3, 0.3, 0.35]], [1, [0.9, 0.85, 0.7]]], wave: triangle, frequency: 3, transform: [{rotate: [0, 0, 90]}, {scale: 1.7}, {rotate: [0, 30, 0]}]}}
  spherical: {type: povray, pigment: {type: spherical, color_map: [[0, [0.1, 0.2, 0.6]], [0.5, [0.9, 0.8, 0.1]], [0.5, [0.8, 0.2, 0.1]], [1, [1, 1, 1]]], transform: [{scale: 0.9}, {translate: [-1.8, 1.1, 0.3]}]}}
  cylindrical: {type: povray, pigment: {type: cylindrical, wave: sine, frequency: 2, phase: 0.1, color_map: [[0, [0.1, 0.5, 0.2]], [1, [0.9, 0.9, 0.3]]], transform: [{scale: 0.6}, {rotate: [0, 0, 35]}, {translate: [0, 0.8, -1]}]}}
  boxed: {type: povray, pigment: {type: boxed, wave: cubic, color_map: [[0, [0.2, 0.1, 0.05]], [0.4, {type: checker, size: 0.15, color1: [0.9, 0.3, 0.1], color2: 0.9}], [1, [0.1, 0.3, 0.9]]], transform: [{scale: 0.7}, {rotate: [20, 30, 0]}, {translate: [1.9, 0.8, 0.2]}]}}
  planar: {type: povray, pigment: {type: planar, wave: scallop, phase: 0.3, color_map: [[0, [0.6, 0.1, 0.5]], [1, [0.9, 0.9, 0.9]]], transform: [{scale: 0.25}, {rotate: [0, 0, 40]}, {translate: [0, 0.45, 1.7]}]}}
shapes:
  - {type: plane, material: floor}
  - {type: sphere, center: [-1.8, 0.8, 0.3], radius: 0.8, material: spherical}
  - {type: sphere, center: [0, 0.8, -1], radius: 0.8, material: cylindrical}
  - {type: sphere, center: [1.9, 0.8, 0.2], radius: 0.8, material: boxed}
  - {type: sphere, center: [0, 0.45, 1.7], radius: 0.45, material: planar}
lights: [{type: point, position: [3, 6, 5], intensity: 0.8}]
