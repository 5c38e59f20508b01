# glint's default scene: plastic, glass, mirror and brushed gold on a checker floor, lit by two
# point lights.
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

integrator: {type: whitted, max_depth: 6, ambient: [0.04, 0.04, 0.05]}

# Three shading models, each a plugin: hall (Hall's model with exact Fresnel: plastic, glass with
# Beer–Lambert absorption, a mirror), and pbr (glTF's metallic-roughness: brushed gold).
materials:
  floor:
    type: hall
    preset: plastic
    specular: 0.25
    exponent: 60
    color: {type: checker, size: 0.5, color1: [0.7, 0.7, 0.7], color2: [0.35, 0.35, 0.37]}
  red: {type: hall, preset: plastic, color: [0.8, 0.15, 0.1]}
  blue: {type: hall, preset: glass, transmittance: [0.55, 0.7, 0.95]}
  gold: {type: pbr, base_color: [1.0, 0.77, 0.34], metallic: 1, roughness: 0.3}
  mirror: {type: hall, preset: mirror, reflectance: [0.85, 0.85, 0.85]}

definitions:
  pebble: {type: sphere, radius: 0.25, material: gold}

shapes:
  - {type: plane, point: [0, 0, 0], normal: [0, 1, 0], material: floor}
  - {type: sphere, center: [-1.2, 1, 0], radius: 1, material: red}
  - {type: sphere, center: [1.3, 0.7, 0.5], radius: 0.7, material: blue}
  - type: polygon
    material: mirror
    vertices: [[-0.4, 0.01, 2.2], [0.4, 0.01, 2.2], [0.4, 0.01, 1.6], [0.1, 0.01, 1.9], [-0.4, 0.01, 1.6]]
  - {type: instance, of: pebble, transform: [{translate: [0.2, 0.25, 1.2]}]}
  - {type: instance, of: pebble, transform: [{scale: 0.6}, {translate: [-0.3, 0.15, 2.6]}]}
  - {type: instance, of: pebble, transform: [{scale: [1.6, 0.6, 1.0]}, {translate: [2.4, 0.15, 1.8]}]}

lights:
  - {type: point, position: [-4, 6, 5], intensity: [0.9, 0.9, 0.85]}
  - {type: point, position: [5, 4, 2], intensity: [0.3, 0.35, 0.45]}
