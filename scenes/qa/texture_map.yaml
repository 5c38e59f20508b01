# QA: texture maps (issue 13 item 4): whole textures picked and blended by a pattern, each shaded with its own pigment, finish and normal; glass blended with paint; a colour entry; entries with textures of their own placed in world space while the pattern has its transform; a checker of textures that differ in finish.
glint: 1
image: {resolution: [160, 120]}
camera: {position: [0, 2.6, 7], look_at: [0, 0.8, 0], fov: 45}
sky: {type: gradient, direction: [0, 1, 0], color_map: [[0, [0.3, 0.4, 0.8]], [1, [0.9, 0.8, 0.5]]]}
materials:
  floor:
    type: povray
    texture_pattern: {type: checker, size: 1.5, transform: [{rotate: [0, 20, 0]}]}
    texture_map:
      - [0, {type: povray_layer, pigment: 0.85, diffuse: 0.7}]
      - [1, {type: povray_layer, pigment: [0.25, 0.3, 0.35], diffuse: 0.5, reflection: 0.25, phong: 0.6}]
  bands:
    type: povray
    texture_pattern: {type: gradient, direction: [1, 0, 0], frequency: 1.5, transform: [{scale: 0.6}, {rotate: [0, 0, 30]}]}
    texture_map:
      - [0.2, {type: povray_layer, pigment: [0.9, 0.2, 0.1], ambient: 0.15, diffuse: 0.7}]
      - [0.8, {type: povray_layer, pigment: [0.1, 0.6, 0.3], ambient: 0.05, diffuse: 0.4, phong: 0.9, phong_size: 60, reflection: 0.4}]
  rings:
    type: povray
    texture_pattern: {type: onion, wave: sine, transform: [{scale: 0.4}, {translate: [0.6, 1.7, 1.8]}]}
    texture_map:
      - [0, {type: povray_layer, pigment: {type: checker, size: 0.25, color1: [0.9, 0.85, 0.3], color2: [0.6, 0.3, 0.1]}, specular: 0.6, roughness: 0.02}]
      - [0.5, [0.2, 0.3, 0.9]]
      - [1, {type: povray_layer, pigment: [0.8, 0.8, 0.85], diffuse: 0.8, normal: {type: gradient, direction: [0, 1, 0], amount: 2, transform: [{scale: 0.2}]}}]
  sectors:
    type: povray
    ior: 1.45
    texture_pattern: {type: radial, frequency: 4, wave: triangle, transform: [{rotate: [90, 0, 0]}, {translate: [2.4, 1, 0]}]}
    texture_map:
      - [0.3, {type: povray_layer, pigment: [0.9, 0.9, 1], filter: 0.85, ambient: 0, diffuse: 0.1, phong: 1, reflection: 0.1}]
      - [0.7, {type: povray_layer, pigment: [0.8, 0.4, 0.1], diffuse: 0.7}]
shapes:
  - {type: plane, material: floor}
  - {type: sphere, center: [-2.4, 1, 0], radius: 1, material: bands}
  - {type: sphere, center: [0, 1, 1], radius: 1, material: rings}
  - {type: sphere, center: [2.4, 1, 0], radius: 1, material: sectors}
lights:
  - {type: point, position: [-6, 9, 7], intensity: 1}
  - {type: point, position: [5, 4, 6], intensity: 0.4}
