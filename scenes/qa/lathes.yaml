# QA: lathes of each spline (linear tube, quadratic vase, cubic goblet, Bezier bulb), a glass
# lathe refracting as one solid, and a lathe cut from a box, over a checker floor.
glint: 1
image: {resolution: [160, 120]}
camera: {position: [0, 3, 11], look_at: [0, 1.2, 0], fov: 48}
background: [0.4, 0.5, 0.7]
integrator: {ambient: 1, max_depth: 9}
materials:
  red: {type: povray, pigment: [0.9, 0.3, 0.2], phong: 0.6}
  blue: {type: povray, pigment: [0.2, 0.6, 0.9], phong: 0.6}
  green: {type: povray, pigment: [0.3, 0.8, 0.4], phong: 0.6}
  gold: {type: povray, pigment: [0.9, 0.8, 0.3], phong: 0.6}
  glass: {type: povray, pigment: 1, transmit: 0.9, ambient: 0, diffuse: 0, ior: 1.5, phong: 0.8}
  teal: {type: povray, pigment: [0.5, 0.9, 0.9]}
  floor: {type: povray, pigment: {type: checker, size: 0.75, color1: 0.9, color2: 0.2}}
shapes:
  - {type: plane, material: floor}
  - {type: lathe, material: red, points: [[0.6, 0], [1, 0], [1, 2.5], [0.6, 2.5], [0.6, 0]],
     transform: [{translate: [-4.5, 0, -1.5]}]}
  - {type: lathe, material: blue, spline: quadratic,
     points: [[0, -1], [0, 0], [1.1, 0.4], [0.5, 1.8], [0.9, 2.8], [1.2, 3.5]],
     transform: [{translate: [-1.5, 0, -1.5]}]}
  - {type: lathe, material: green, spline: cubic,
     points: [[0, -0.5], [0, 0], [0.9, 0.1], [0.15, 0.6], [0.15, 1.6], [1, 2.4], [0.9, 3], [0.5, 3.2]],
     transform: [{translate: [1.5, 0, -1.5]}]}
  - {type: lathe, material: gold, spline: bezier,
     points: [[0, 0], [1.5, 0], [1.5, 1.4], [0.4, 1.6], [0.4, 1.6], [0.2, 1.8], [0.6, 2.4], [0, 2.6]],
     transform: [{translate: [4.5, 0, -1.5]}]}
  - {type: lathe, material: glass, points: [[0, 0], [1, 0.8], [0.4, 2], [0, 2.2]],
     transform: [{translate: [-2.8, 0, 2]}]}
  - type: csg
    operation: difference
    material: teal
    transform: [{translate: [1.5, 0, 2]}]
    children:
      - {type: box, corner1: [-0.9, 0, -0.9], corner2: [0.9, 1.6, 0.9]}
      - {type: lathe, spline: cubic, points: [[0, -0.5], [0, 0], [1, 0.5], [0.8, 1.4], [0, 1.8], [0, 2]],
         transform: [{translate: [0.5, 0.6, 0.5]}]}
lights: [{type: point, position: [-6, 12, 8], intensity: 1}, {type: point, position: [7, 6, 4], intensity: 0.4}]
