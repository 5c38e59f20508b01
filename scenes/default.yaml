# glint's default scene: spheres on a plane, lit by two point lights.
glint: 1

image:
  resolution: [640, 360]
  spp: 4

camera:
  type: perspective
  position: [0, 1.6, 6]
  look_at: [0, 0.8, 0]
  up: [0, 1, 0]
  fov: 40

background: [0.05, 0.07, 0.1]

materials:
  floor: {type: diffuse, color: [0.7, 0.7, 0.7]}
  red: {type: diffuse, color: [0.8, 0.15, 0.1]}
  blue: {type: diffuse, color: [0.1, 0.25, 0.8]}
  gold: {type: diffuse, color: [0.85, 0.65, 0.2]}

definitions:
  pebble: {type: sphere, radius: 0.25, material: gold}

shapes:
  - {type: plane, point: [0, 0, 0], normal: [0, 1, 0], material: floor}
  - {type: sphere, center: [-1.2, 1, 0], radius: 1, material: red}
  - {type: sphere, center: [1.3, 0.7, 0.5], radius: 0.7, material: blue}
  - type: polygon
    material: gold
    vertices: [[-0.4, 0.01, 2.2], [0.4, 0.01, 2.2], [0.4, 0.01, 1.6], [0.1, 0.01, 1.9], [-0.4, 0.01, 1.6]]
  - {type: instance, of: pebble, transform: [{translate: [0.2, 0.25, 1.2]}]}
  - {type: instance, of: pebble, transform: [{scale: 0.6}, {translate: [-0.3, 0.15, 2.6]}]}
  - {type: instance, of: pebble, transform: [{scale: [1.6, 0.6, 1.0]}, {translate: [2.4, 0.15, 1.8]}]}

lights:
  - {type: point, position: [-4, 6, 5], intensity: [0.9, 0.9, 0.85]}
  - {type: point, position: [5, 4, 2], intensity: [0.3, 0.35, 0.45]}
