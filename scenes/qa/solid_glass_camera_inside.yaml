# QA: the camera inside a large glass box (ior 1.5) and looking at a cylinder: camera rays start in glass (closed solids count as containing the camera) and refract out through the box's faces.
glint: 1
image: {resolution: [160, 120]}
camera: {position: [0, 0.5, 1], look_at: [0, -1, -3], fov: 70}
background: [0.5, 0.6, 0.9]
integrator: {ambient: 1, max_depth: 7}
materials:
  glass: {type: povray, pigment: 1, transmit: 1, ambient: 0, diffuse: 0, ior: 1.5}
  floor: {type: povray, pigment: [0.8, 0.8, 0.7]}
  ball: {type: povray, pigment: [0.9, 0.6, 0.1]}
shapes:
  - {type: plane, point: [0, -3, 0], normal: [0, 1, 0], material: floor}
  - {type: box, corner1: [-2.5, -2, -2.5], corner2: [2.5, 2, 2.5], material: glass, transform: [{rotate: [0, 20, 0]}]}
  - {type: cylinder, base: [1.5, -3, -6], cap: [1.5, -1, -6], radius: 1, material: ball}
lights: [{type: point, position: [2, 8, 2], intensity: 1}]
