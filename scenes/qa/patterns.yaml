# QA: the deterministic pigment patterns (gradient, marble, wood, onion, leopard, radial, spiral1, spiral2, hexagon, brick) with colour maps, wave forms, frequency, phase and their own transforms.
glint: 1
image: {resolution: [200, 150]}
camera: {position: [0, 3.2, 7], look_at: [0, 0.7, 0], fov: 45}
integrator: {ambient: 1}
materials:
  floor: {type: povray, pigment: {type: hexagon, color1: [0.8, 0.8, 0.7], color2: [0.3, 0.3, 0.35], color3: [0.6, 0.5, 0.4], transform: [{scale: 0.4}, {rotate: [0, 20, 0]}]}}
  grad: {type: povray, pigment: {type: gradient, direction: [1, 1, 0], color_map: [[0, [0.9, 0.2, 0.1]], [0.3, [0.9, 0.8, 0.1]], [0.6, [0.1, 0.3, 0.9]], [0.6, [0.1, 0.8, 0.3]], [1, [0.9, 0.2, 0.1]]], transform: [{scale: 0.5}]}}
  marble: {type: povray, pigment: {type: marble, color_map: [[0.1, 0.9], [0.9, [0.2, 0.1, 0.3]]], frequency: 2, phase: 0.15, transform: [{scale: 0.6}, {rotate: [0, 0, 40]}]}}
  wood: {type: povray, pigment: {type: wood, color_map: [[0, [0.8, 0.55, 0.3]], [1, [0.35, 0.18, 0.06]]], transform: [{scale: 0.15}, {rotate: [70, 0, 10]}, {translate: [2, 0.8, 0]}]}}
  onion: {type: povray, pigment: {type: onion, wave: sine, color_map: [[0, [0.9, 0.9, 0.2]], [1, [0.2, 0.5, 0.2]]], transform: [{scale: 0.3}, {translate: [-2, 0.8, 0]}]}}
  leopard: {type: povray, pigment: {type: leopard, color_map: [[0, [0.9, 0.7, 0.3]], [0.3, [0.2, 0.1, 0.0]]], transform: [{scale: 0.08}]}}
  radial: {type: povray, pigment: {type: radial, frequency: 6, wave: triangle, color_map: [[0, [0.9, 0.1, 0.1]], [1, [1, 1, 1]]], transform: [{rotate: [90, 0, 0]}, {translate: [0, 0.8, 1.5]}]}}
  spiral: {type: povray, pigment: {type: spiral1, arms: 3, color_map: [[0, [0.1, 0.1, 0.5]], [1, [0.9, 0.9, 1]]], transform: [{scale: 0.5}, {rotate: [90, 0, 0]}, {translate: [2.4, 0.3, 2.2]}]}}
  spiral2: {type: povray, pigment: {type: spiral2, arms: 2, color_map: [[0, [0.6, 0.1, 0.4]], [1, [1, 0.9, 0.5]]], frequency: 1.5, transform: [{scale: 0.3}, {rotate: [70, 30, 0]}, {translate: [-2.7, 0.45, 1.5]}]}}
  brick: {type: povray, pigment: {type: brick, color1: 0.6, color2: [0.6, 0.2, 0.1], brick_size: [0.8, 0.3, 0.45], mortar: 0.05}}
shapes:
  - {type: plane, material: floor}
  - {type: sphere, center: [-2, 0.8, 0], radius: 0.8, material: onion}
  - {type: sphere, center: [0, 0.8, -1.2], radius: 0.8, material: grad}
  - {type: sphere, center: [2, 0.8, 0], radius: 0.8, material: wood}
  - {type: sphere, center: [0, 0.5, 1.5], radius: 0.5, material: radial}
  - {type: sphere, center: [-1.1, 0.35, 2.2], radius: 0.35, material: leopard}
  - {type: sphere, center: [1.2, 0.4, 2.0], radius: 0.4, material: marble, transform: [{scale: [1.5, 1, 1]}]}
  - {type: sphere, center: [2.4, 0.3, 2.2], radius: 0.3, material: spiral}
  - {type: sphere, center: [-2.7, 0.45, 1.5], radius: 0.45, material: spiral2}
  - type: mesh
    material: brick
    vertices: [[-0.5, 0, -0.5], [0.5, 0, -0.5], [0.5, 1, -0.5], [-0.5, 1, -0.5], [-0.5, 0, 0.5], [0.5, 0, 0.5], [0.5, 1, 0.5], [-0.5, 1, 0.5]]
    faces: [[0, 3, 2, 1], [4, 5, 6, 7], [0, 1, 5, 4], [2, 3, 7, 6], [1, 2, 6, 5], [0, 4, 7, 3]]
    transform: [{scale: [1.6, 1.2, 0.6]}, {rotate: [0, 25, 0]}, {translate: [-2.6, 0, -2]}]
lights: [{type: point, position: [3, 6, 5], intensity: 0.8}]
