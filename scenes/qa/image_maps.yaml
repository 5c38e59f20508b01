# QA: image textures with POV-Ray's projections (POV-Ray's image_map): a planar image with
# `once` (the wall behind shows through around it), a spherical and a cylindrical one
# (bilinear; the cylinder with `once`), a torus, an RGBA image whose alpha is transmit
# (channels filter_transmit, with transmit_all), and a power-law gamma with filter_all.
# images/qa_pattern.png (32x16 colour bands with a dark grid) and images/qa_alpha.png (16x16,
# alpha falling to 0 along x in its lower half) were written for this scene.
glint: 1
image: {resolution: [160, 120]}
camera: {position: [0, 3, 12], look_at: [0, 1.2, 0], fov: 46}
background: [0.2, 0.3, 0.5]
integrator: {ambient: 1, max_depth: 5}
materials:
  floor: {type: povray, pigment: {type: checker, color1: 0.8, color2: 0.3}}
  wall: {type: povray, pigment: {type: checker, size: 0.7, color1: [0.9, 0.5, 0.2], color2: [0.2, 0.5, 0.9]}}
  poster:
    type: povray
    pigment: {type: image, file: images/qa_pattern.png, colorspace: srgb_encoded,
                      projection: planar, once: true, filter: closest, mipmap: none,
                      transform: [{scale: [2.4, 2.4, 1]}, {translate: [-6, -0.3, -1]}]}
    filter_transmit: {type: image, file: images/qa_pattern.png, colorspace: srgb_encoded,
                      projection: planar, once: true, filter: closest, mipmap: none,
                      transform: [{scale: [2.4, 2.4, 1]}, {translate: [-6, -0.3, -1]}], channels: filter_transmit}
  globe:
    type: povray
    pigment: {type: image, file: images/qa_pattern.png, colorspace: srgb_encoded,
              projection: spherical, filter: bilinear, mipmap: none,
              transform: [{rotate: [-20, 70, 0]}, {translate: [-1, 0.4, 0]}]}
  drum:
    type: povray
    pigment: {type: image, file: images/qa_pattern.png, colorspace: srgb_encoded,
                    projection: cylindrical, once: true, filter: bilinear, mipmap: none,
                    transform: [{translate: [0, -0.2, 0]}, {scale: [0.9, 3, 0.9]}, {rotate: [0, -50, 0]}, {translate: [2, -0.4, 0]}]}
    filter_transmit: {type: image, file: images/qa_pattern.png, colorspace: srgb_encoded,
                    projection: cylindrical, once: true, filter: bilinear, mipmap: none,
                    transform: [{translate: [0, -0.2, 0]}, {scale: [0.9, 3, 0.9]}, {rotate: [0, -50, 0]}, {translate: [2, -0.4, 0]}], channels: filter_transmit}
  ring:
    type: povray
    pigment: {type: image, file: images/qa_pattern.png, colorspace: srgb_encoded,
              projection: torus, filter: closest, mipmap: none,
              transform: [{rotate: [50, -30, 0]}, {translate: [4.6, 1.2, 0]}]}
  pane:
    type: povray
    pigment: {type: image, file: images/qa_alpha.png, colorspace: srgb_encoded,
                    projection: planar, filter: bilinear, mipmap: none,
                    transform: [{scale: [2.2, 2.2, 1]}, {rotate: [0, -15, 0]}, {translate: [-4.2, 2.3, 0]}]}
    filter_transmit: {type: image, file: images/qa_alpha.png, colorspace: srgb_encoded,
                    projection: planar, filter: bilinear, mipmap: none,
                    transform: [{scale: [2.2, 2.2, 1]}, {rotate: [0, -15, 0]}, {translate: [-4.2, 2.3, 0]}], channels: filter_transmit, transmit_all: 0.2}
  tinted:
    type: povray
    pigment: {type: image, file: images/qa_pattern.png, colorspace: data, gamma: 2.2,
              projection: planar, filter: closest, mipmap: none,
              transform: [{scale: [2, 2, 1]}, {rotate: [0, 20, 0]}, {translate: [1.8, 2.6, 0]}]}
    filter: 0.6
shapes:
  - {type: plane, material: floor, transform: [{translate: [0, -1, 0]}]}
  - {type: plane, normal: [0, 0, 1], material: wall, transform: [{translate: [0, 0, -3]}]}
  - {type: polygon, material: poster, vertices: [[-7, -1, -1], [-2.9, -1, -1], [-2.9, 2.6, -1], [-7, 2.6, -1]]}
  - {type: sphere, center: [-1, 0.4, 0], radius: 1.2, material: globe}
  - {type: cylinder, base: [2, -0.4, 0], cap: [2, 2.6, 0], radius: 0.9, open: true, material: drum}
  - {type: torus, major_radius: 1, minor_radius: 0.4, material: ring,
     transform: [{rotate: [50, -30, 0]}, {translate: [4.6, 1.2, 0]}]}
  - {type: polygon, material: pane, vertices: [[0.05, 0.05, 0], [2.15, 0.05, 0], [2.15, 2.15, 0], [0.05, 2.15, 0]],
     transform: [{rotate: [0, -15, 0]}, {translate: [-4.2, 2.3, 0]}]}
  - {type: polygon, material: tinted, vertices: [[0.05, 0.05, 0], [1.95, 0.05, 0], [1.95, 1.95, 0], [0.05, 1.95, 0]],
     transform: [{rotate: [0, 20, 0]}, {translate: [1.8, 2.6, 0]}]}
lights: [{type: point, position: [-6, 12, 9], intensity: 1}, {type: point, position: [6, 5, 6], intensity: 0.5}]
