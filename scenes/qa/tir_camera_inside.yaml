# QA: the camera inside a large glass sphere (ior 1.5) looking out: rays beyond the critical angle are totally internally reflected (POV-Ray starts camera rays inside the objects that contain the camera).
glint: 1
image: {resolution: [160, 120]}
camera: {position: [0, 0.5, 1], look_at: [0, -1.2, -3], fov: 80}
background: [0.5, 0.6, 0.9]
integrator: {ambient: 1, max_depth: 7}
materials:
  glass: {type: povray, pigment: 1, transmit: 1, ambient: 0, diffuse: 0, ior: 1.5}
  floor: {type: povray, pigment: {type: checker, size: 2, color1: 0.9, color2: [0.2, 0.1, 0.1]}}
  ball: {type: povray, pigment: [0.9, 0.6, 0.1]}
shapes:
  - {type: polygon, material: floor, vertices: [[-8, -3, -12], [8, -3, -12], [8, -3, 6], [-8, -3, 6]]}
  - {type: sphere, center: [0, 0, 0], radius: 2.5, material: glass}
  - {type: sphere, center: [1.5, 0, -6], radius: 1, material: ball}
lights: [{type: point, position: [2, 8, 2], intensity: 1}]
