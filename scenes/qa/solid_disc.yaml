# QA: analytic discs — a full disc facing the camera, an annulus (hole_radius) tilted over the floor casting a ring shadow, and one scaled to an ellipse.
glint: 1
image: {resolution: [160, 120]}
camera: {position: [1, 3, 6], look_at: [0, 0.8, 0], fov: 50}
integrator: {ambient: 1}
materials:
  floor: {type: povray, pigment: [0.8, 0.8, 0.7]}
  red: {type: povray, pigment: [0.9, 0.3, 0.2], phong: 0.6, phong_size: 40}
  blue: {type: povray, pigment: [0.3, 0.4, 0.9]}
  green: {type: povray, pigment: [0.3, 0.8, 0.3]}
shapes:
  - {type: plane, normal: [0, 1, 0], material: floor}
  - {type: disc, center: [-1.8, 1, -1], normal: [0.2, 0, 1], radius: 0.9, material: red}
  - {type: disc, center: [0.2, 1.2, 0], normal: [0.3, 1, 0.4], radius: 1, hole_radius: 0.5, material: blue}
  - {type: disc, center: [0, 0, 0], normal: [0, 0, 1], radius: 0.5, material: green, transform: [{scale: [1.6, 0.8, 1]}, {rotate: [0, -40, 0]}, {translate: [1.9, 0.6, 1]}]}
lights: [{type: point, position: [3, 6, 4], intensity: 1}]
