# QA (report only): crackle (its forms, metrics, offset, solid) on spheres over a wrinkles floor; crackle's points and wrinkles' noise are glint's own, not POV-Ray's, so these are measured, not gated.
glint: 1
image: {resolution: [200, 150]}
camera: {position: [0, 3.2, 7], look_at: [0, 0.7, 0], fov: 45}
integrator: {ambient: 1}
materials:
  floor: {type: povray, pigment: {type: wrinkles, color_map: [[0, [0.2, 0.15, 0.1]], [1, [0.9, 0.85, 0.7]]], transform: [{scale: 0.8}]}}
  walls: {type: povray, pigment: {type: crackle, color_map: [[0, [0.1, 0.1, 0.1]], [0.3, [0.9, 0.8, 0.6]], [1, [0.6, 0.3, 0.1]]], transform: [{scale: 0.3}]}}
  cells: {type: povray, pigment: {type: crackle, form: [1, 0, 0], metric: 1, color_map: [[0, [0.9, 0.9, 1]], [1, [0.1, 0.2, 0.6]]], transform: [{scale: 0.4}]}}
  glass: {type: povray, pigment: {type: crackle, solid: true, color_map: [[0, [1, 0, 0]], [0.5, [0, 1, 0]], [1, [0, 0, 1]]], transform: [{scale: 0.35}]}}
  round: {type: povray, pigment: {type: crackle, form: [-1, 1, 0.5], offset: 0.2, metric: 3, color_map: [[0, 0], [1, 1]], transform: [{scale: 0.25}]}}
shapes:
  - {type: plane, material: floor}
  - {type: sphere, center: [-2, 0.8, 0], radius: 0.8, material: walls}
  - {type: sphere, center: [0, 0.8, -1.2], radius: 0.8, material: cells}
  - {type: sphere, center: [2, 0.8, 0], radius: 0.8, material: glass}
  - {type: sphere, center: [0, 0.6, 1.5], radius: 0.6, material: round}
lights: [{type: point, position: [3, 6, 5], intensity: 0.8}]
