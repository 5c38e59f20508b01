# QA: POV-Ray's average pigment (weighted mean of a pigment_map): colours, patterns and a checker with their own transforms, unequal weights and a nested average.
glint: 1
image: {resolution: [200, 150]}
camera: {position: [0, 3.2, 7], look_at: [0, 0.7, 0], fov: 45}
integrator: {ambient: 1}
materials:
  floor: {type: povray, pigment: {type: average, color_map: [[0.25, {type: gradient, direction: [1, 0, 0], color_map: [[0, [0.9, 0.2, 0.1]], [1, [0.1, 0.2, 0.9]]], transform: [{scale: 3}]}], [0.5, [0.8, 0.8, 0.7]], [1, {type: checker, size: 0.5, filter: point, color1: [0.1, 0.5, 0.2], color2: [0.9, 0.9, 0.9], transform: [{rotate: [0, 20, 0]}]}]]}}
  halves: {type: povray, pigment: {type: average, color_map: [[1, [1, 0, 0]], [1, [0, 0, 1]]]}}
  rings: {type: povray, pigment: {type: average, color_map: [[0.4, {type: onion, color_map: [[0, [0.9, 0.9, 0.2]], [1, [0.2, 0.5, 0.2]]], transform: [{scale: 0.3}, {translate: [-2, 0.8, 0]}]}], [0.8, {type: gradient, direction: [0, 1, 0], wave: triangle, color_map: [[0, [0.1, 0.1, 0.6]], [1, [0.9, 0.6, 0.3]]], transform: [{scale: 0.5}]}]]}}
  nested: {type: povray, pigment: {type: average, color_map: [[0.3, {type: average, color_map: [[0.5, [0.2, 0.9, 0.2]], [1, {type: radial, color_map: [[0, [0, 1, 1]], [1, [1, 0, 1]]]}]]}], [0.6, {type: wood, color_map: [[0, [0.8, 0.55, 0.3]], [1, [0.35, 0.18, 0.06]]], transform: [{scale: 0.15}, {rotate: [70, 0, 10]}, {translate: [2, 0.8, 0]}]}]]}}
  grey: {type: povray, pigment: {type: average}}
shapes:
  - {type: plane, material: floor}
  - {type: sphere, center: [-2, 0.8, 0], radius: 0.8, material: rings}
  - {type: sphere, center: [0, 0.8, -1.2], radius: 0.8, material: halves}
  - {type: sphere, center: [2, 0.8, 0], radius: 0.8, material: nested}
  - {type: sphere, center: [0, 0.6, 1.5], radius: 0.6, material: grey}
lights: [{type: point, position: [3, 6, 5], intensity: 0.8}]
