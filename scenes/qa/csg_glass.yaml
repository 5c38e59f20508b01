# QA: glass CSG refracts as one object: a glass lens (intersection of two spheres) and a glass
# merge of two spheres over a checker floor; the rays cross the combined surface only.
glint: 1
image: {resolution: [160, 120]}
camera: {position: [0, 1.5, 6], look_at: [0, 0.8, 0], fov: 40}
background: [0.4, 0.5, 0.7]
integrator: {ambient: 1, max_depth: 9}
materials:
  glass: {type: povray, pigment: 1, transmit: 0.9, ambient: 0, diffuse: 0, ior: 1.5}
  floor: {type: povray, pigment: {type: checker, size: 0.5, color1: 0.9, color2: 0.15}}
shapes:
  - {type: plane, material: floor}
  - type: csg
    operation: intersection
    material: glass
    transform: [{rotate: [0, 90, 0]}, {translate: [-1.2, 1, 0]}]
    children:
      - {type: sphere, center: [-0.6, 0, 0], radius: 1}
      - {type: sphere, center: [0.6, 0, 0], radius: 1}
  - type: csg
    operation: merge
    material: glass
    transform: [{translate: [1.2, 1, 0]}]
    children:
      - {type: sphere, center: [0, -0.3, 0], radius: 0.6}
      - {type: sphere, center: [0, 0.35, 0], radius: 0.5}
lights: [{type: point, position: [0, 6, 6], intensity: 1}]
