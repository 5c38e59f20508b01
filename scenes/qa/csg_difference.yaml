# QA: CSG difference, merge, inverse and clipped_by: a sphere with a spherical bite (the bite's
# inner face turned outwards), a merged pair of spheres minus a third, an inverted sphere cut
# out of a half-space floor block, and a bowl (a sphere clipped by a half-space, no lid).
glint: 1
image: {resolution: [160, 120]}
camera: {position: [0, 2.5, 6], look_at: [0, 0.6, 0], fov: 42}
background: [0.1, 0.1, 0.15]
integrator: {ambient: 1}
materials:
  red: {type: povray, pigment: [0.8, 0.2, 0.15], phong: 0.4}
  green: {type: povray, pigment: [0.2, 0.7, 0.3]}
  white: {type: povray, pigment: [0.8, 0.8, 0.75]}
  floor: {type: povray, pigment: [0.6, 0.6, 0.6]}
shapes:
  - {type: plane, normal: [0, 1, 0], material: floor}
  - type: csg
    operation: difference
    transform: [{translate: [-2, 1, 0]}]
    children:
      - {type: sphere, radius: 0.9, material: red}
      - {type: sphere, center: [0.5, 0.4, 0.6], radius: 0.6, material: green}
  - type: csg
    operation: difference
    material: white
    transform: [{rotate: [0, -20, 0]}, {translate: [0, 0.8, 0]}]
    children:
      - type: csg
        operation: merge
        children:
          - {type: sphere, center: [-0.35, 0, 0], radius: 0.6}
          - {type: sphere, center: [0.35, 0, 0], radius: 0.6}
      - {type: sphere, center: [0, 0.3, 0.5], radius: 0.45, material: green}
  - type: csg
    operation: intersection
    material: green
    transform: [{translate: [2, 0, 0.2]}]
    children:
      - {type: sphere, center: [0, 0.6, 0], radius: 0.8}
      - type: csg
        operation: union
        inverse: true
        children: [{type: sphere, center: [0, 1.1, 0.4], radius: 0.55, material: red}]
  - type: csg
    operation: union
    material: white
    transform: [{rotate: [-35, 0, 0]}, {translate: [0, 0.5, 2]}]
    children: [{type: sphere, radius: 0.5}]
    clipped_by: [{type: plane, normal: [0, 1, 0], point: [0, 0.1, 0]}]
lights:
  - {type: point, position: [3, 5, 4], intensity: 1}
