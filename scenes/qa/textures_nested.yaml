# QA: textures nested in textures (a checker of a gradient and a hexagon; a gradient whose colour map holds a checker and a wood), each with its own transform, on a stretched sphere and an instance.
glint: 1
image: {resolution: [160, 120]}
camera: {position: [0, 4, 4.5], look_at: [0, 0.4, 0], fov: 50}
integrator: {ambient: 1}
materials:
  floor: {type: povray, pigment: {type: checker, size: 0.7, transform: [{rotate: [0, 25, 0]}], color1: {type: gradient, direction: [1, 0, 1], color_map: [[0, [1, 0, 0]], [1, [1, 1, 0]]], transform: [{scale: 0.3}, {rotate: [0, 10, 0]}]}, color2: {type: hexagon, color1: 0.2, color2: 0.5, color3: 0.8, transform: [{scale: 0.15}]}}}
  ball: {type: povray, pigment: {type: gradient, direction: [0, 1, 0], transform: [{scale: 0.8}, {translate: [0, 0.3, 0]}], color_map: [[0, [0.1, 0.2, 0.8]], [0.5, {type: checker, size: 0.2, color1: 1, color2: [0.9, 0.3, 0.1], transform: [{rotate: [30, 0, 0]}]}], [1, {type: wood, color_map: [[0, [0.8, 0.5, 0.2]], [1, [0.3, 0.1, 0.0]]], transform: [{scale: 0.1}]}]]}}
definitions:
  pebble: {type: sphere, radius: 0.5, material: ball}
shapes:
  - {type: plane, material: floor}
  - {type: sphere, center: [-0.8, 1, 0], radius: 1, material: ball, transform: [{scale: [1, 1.2, 1]}]}
  - {type: instance, of: pebble, transform: [{scale: 1.2}, {translate: [1.4, 0.6, 0.8]}]}
lights: [{type: point, position: [3, 5, 4], intensity: 1}]
