# QA: text in POV-Ray's fonts — timrom with kerning ("AV"), counters and a space, cyrvetic and
# timrom's straight-edged glyphs with a vector offset, non-uniform scale and rotation, crystal
# lying flat, and a box with a text cut through it (csg difference).
glint: 1
image: {resolution: [160, 120]}
camera: {position: [-0.2, 2.2, 5.5], look_at: [0, 0.9, 0], fov: 55}
background: [0.1, 0.12, 0.2]
integrator: {ambient: 1}
materials:
  floor: {type: povray, pigment: [0.8, 0.8, 0.7]}
  red: {type: povray, pigment: [0.9, 0.2, 0.15], phong: 0.5}
  blue: {type: povray, pigment: [0.2, 0.3, 0.9], specular: 0.4, roughness: 0.02}
  gold: {type: povray, pigment: [0.9, 0.7, 0.2]}
  green: {type: povray, pigment: [0.3, 0.8, 0.3]}
shapes:
  - {type: plane, normal: [0, 1, 0], material: floor}
  - {type: text, font: timrom.ttf, string: "AVote glint", thickness: 0.3, material: red,
     transform: [{translate: [-2.4, 1.5, 0]}]}
  - {type: text, font: timrom.ttf, string: "[4#]+", thickness: 0.5, offset: [0.05, 0.03, 0],
     material: blue, transform: [{scale: [1.2, 1, 1]}, {rotate: [0, -25, 0]}, {translate: [0.4, 0.3, 0.8]}]}
  - type: csg
    operation: difference
    material: gold
    transform: [{rotate: [-20, 0, 0]}, {translate: [-2.7, 0.05, 0.5]}]
    children:
      - {type: box, corner1: [-0.1, -0.1, 0.05], corner2: [2.55, 0.8, 0.4]}
      - {type: text, font: cyrvetic.ttf, string: "MAZE", thickness: 0.5, transform: [{translate: [0.05, 0.05, 0]}]}
  - {type: text, font: crystal.ttf, string: "Sa", thickness: 0.15, material: green,
     transform: [{rotate: [90, 0, 0]}, {translate: [1.0, 0.16, 2.0]}]}
lights:
  - {type: point, position: [-4, 8, 6], intensity: 1}
  - {type: point, position: [5, 4, 3], intensity: 0.4}
