# QA (report only): the noise patterns bozo and granite and turbulent marble and wood; glint's noise is Perlin's improved noise, not POV-Ray's, so these are measured, not gated.
glint: 1
image: {resolution: [200, 150]}
camera: {position: [0, 3.2, 7], look_at: [0, 0.7, 0], fov: 45}
integrator: {ambient: 1}
materials:
  floor: {type: povray, pigment: {type: granite, color_map: [[0, [0.8, 0.75, 0.7]], [0.5, [0.5, 0.45, 0.4]], [1, [0.1, 0.1, 0.1]]], transform: [{scale: 2}]}}
  bozo: {type: povray, pigment: {type: bozo, color_map: [[0, [0.2, 0.3, 0.9]], [0.5, [0.9, 0.9, 0.9]], [1, [0.9, 0.2, 0.1]]], transform: [{scale: 0.3}]}}
  cloud: {type: povray, pigment: {type: bozo, turbulence: [0.6, 0.6, 0.6], color_map: [[0, [0.3, 0.5, 1]], [0.5, [0.3, 0.5, 1]], [1, 1]], transform: [{scale: 0.5}]}}
  marble: {type: povray, pigment: {type: marble, turbulence: [1, 1, 1], color_map: [[0, 0.9], [0.8, 0.85], [1, [0.2, 0.1, 0.1]]], transform: [{scale: 0.7}]}}
  wood: {type: povray, pigment: {type: wood, turbulence: [0.05, 0.05, 0.05], octaves: 3, color_map: [[0, [0.8, 0.55, 0.3]], [1, [0.35, 0.18, 0.06]]], transform: [{scale: 0.15}, {rotate: [70, 0, 10]}]}}
shapes:
  - {type: plane, material: floor}
  - {type: sphere, center: [-2, 0.8, 0], radius: 0.8, material: bozo}
  - {type: sphere, center: [0, 0.8, -1.2], radius: 0.8, material: cloud}
  - {type: sphere, center: [2, 0.8, 0], radius: 0.8, material: marble}
  - {type: sphere, center: [0, 0.6, 1.5], radius: 0.6, material: wood}
lights: [{type: point, position: [3, 6, 5], intensity: 0.8}]
