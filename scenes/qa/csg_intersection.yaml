# QA: CSG intersection: a lens of two spheres (each with its own colour), a sphere cut by two
# planes into a slab, and a hemisphere (sphere ∩ half-space) with the cut face towards the light.
glint: 1
image: {resolution: [160, 120]}
camera: {position: [0, 2, 6], look_at: [0, 0.7, 0], fov: 40}
background: [0.1, 0.1, 0.15]
integrator: {ambient: 1}
materials:
  red: {type: povray, pigment: [0.8, 0.2, 0.15], phong: 0.5}
  blue: {type: povray, pigment: [0.2, 0.3, 0.8], phong: 0.5}
  gold: {type: povray, pigment: [0.8, 0.6, 0.2]}
  floor: {type: povray, pigment: [0.6, 0.6, 0.6]}
shapes:
  - {type: plane, normal: [0, 1, 0], material: floor}
  - type: csg
    operation: intersection
    transform: [{rotate: [0, 30, 0]}, {translate: [-1.8, 1, 0]}]
    children:
      - {type: sphere, center: [-0.5, 0, 0], radius: 1, material: red}
      - {type: sphere, center: [0.5, 0, 0], radius: 1, material: blue}
  - type: csg
    operation: intersection
    material: gold
    transform: [{rotate: [20, 0, 10]}, {translate: [0, 1, 0]}]
    children:
      - {type: sphere, radius: 0.9}
      - {type: plane, normal: [0, 1, 0], point: [0, 0.4, 0]}
      - {type: plane, normal: [0, -1, 0], point: [0, -0.4, 0]}
  - type: csg
    operation: intersection
    transform: [{rotate: [-50, 0, -30]}, {translate: [1.8, 0.9, 0.3]}]
    children:
      - {type: sphere, radius: 0.8, material: blue}
      - {type: plane, normal: [0, -1, 0], material: red}
lights:
  - {type: point, position: [3, 5, 4], intensity: 1}
