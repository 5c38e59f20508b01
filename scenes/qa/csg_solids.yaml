# QA: CSG over the analytic solids: a box drilled by three cylinders (longer than the box), a
# rounded block (box ∩ sphere), a torus cut by a box, and an open tube intersected with a
# sphere (the sphere's caps show inside the tube's radius, as POV-Ray classifies open solids).
glint: 1
image: {resolution: [160, 120]}
camera: {position: [0, 3, 6.5], look_at: [0, 0.6, 0], fov: 42}
background: [0.1, 0.1, 0.15]
integrator: {ambient: 1}
materials:
  red: {type: povray, pigment: [0.8, 0.2, 0.15], phong: 0.4}
  green: {type: povray, pigment: [0.2, 0.7, 0.3]}
  white: {type: povray, pigment: [0.8, 0.8, 0.75]}
  gold: {type: povray, pigment: [0.8, 0.6, 0.2], phong: 0.6}
  floor: {type: povray, pigment: [0.6, 0.6, 0.6]}
shapes:
  - {type: plane, normal: [0, 1, 0], material: floor}
  - type: csg
    operation: difference
    material: white
    transform: [{rotate: [0, 25, 0]}, {translate: [-2, 0.7, 0]}]
    children:
      - {type: box, corner1: [-0.7, -0.7, -0.7], corner2: [0.7, 0.7, 0.7]}
      - {type: cylinder, base: [-1, 0, 0], cap: [1, 0, 0], radius: 0.35, material: red}
      - {type: cylinder, base: [0, -1, 0], cap: [0, 1, 0], radius: 0.35, material: green}
      - {type: cylinder, base: [0, 0, -1], cap: [0, 0, 1], radius: 0.35, material: gold}
  - type: csg
    operation: intersection
    material: gold
    transform: [{rotate: [0, -30, 0]}, {translate: [0, 0.65, -0.3]}]
    children:
      - {type: box, corner1: [-0.6, -0.6, -0.6], corner2: [0.6, 0.6, 0.6]}
      - {type: sphere, radius: 0.8, material: red}
  - type: csg
    operation: intersection
    material: green
    transform: [{rotate: [60, 0, 0]}, {translate: [2, 0.8, 0]}]
    children:
      - {type: torus, major_radius: 0.6, minor_radius: 0.22}
      - {type: box, corner1: [-1, -1, -1], corner2: [0.3, 1, 1], material: white}
  - type: csg
    operation: intersection
    transform: [{rotate: [-40, 0, 0]}, {translate: [0.2, 0.5, 1.9]}]
    children:
      - {type: cylinder, base: [0, -1, 0], cap: [0, 1, 0], radius: 0.3, open: true, material: red}
      - {type: sphere, radius: 0.45, material: white}
lights:
  - {type: point, position: [3, 6, 4], intensity: 1}
