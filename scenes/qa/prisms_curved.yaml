# QA: prisms of curves and conic sweeps: the manual's quadratic and cubic frames (control points
# before, and for cubic after, each outline), a Bezier rounded square with a hole, a conic square
# from a cap at 0.3 and a quadratic conic prism from its apex, one cut from a box.
glint: 1
image: {resolution: [160, 120]}
camera: {position: [0, 8, 11], look_at: [-0.5, 0.3, 0.5], fov: 48}
background: [0.4, 0.5, 0.7]
integrator: {ambient: 1}
materials:
  red: {type: povray, pigment: [0.9, 0.3, 0.2], phong: 0.6}
  blue: {type: povray, pigment: [0.2, 0.6, 0.9], phong: 0.6}
  green: {type: povray, pigment: [0.3, 0.8, 0.4], phong: 0.6}
  orange: {type: povray, pigment: [0.9, 0.5, 0.2]}
  violet: {type: povray, pigment: [0.4, 0.5, 0.9], phong: 0.5}
  pink: {type: povray, pigment: [0.8, 0.4, 0.9]}
  floor: {type: povray, pigment: {type: checker, size: 0.75, color1: 0.9, color2: 0.2}}
shapes:
  - {type: plane, material: floor}
  - {type: prism, material: red, spline: quadratic, heights: [0, 1],
     contours: [[[1, -1], [0, 0], [6, 0], [6, 8], [0, 8], [0, 0]], [[2, 0], [1, 1], [5, 1], [5, 7], [1, 7], [1, 1]]],
     transform: [{scale: 0.35}, {translate: [-4.8, 0, -4]}]}
  - {type: prism, material: blue, spline: cubic, heights: [0, 1],
     contours: [[[1, -1], [0, 0], [6, 0], [6, 8], [0, 8], [0, 0], [-1, 1]], [[2, 0], [1, 1], [5, 1], [5, 7], [1, 7], [1, 1], [0, 2]]],
     transform: [{scale: 0.3}, {translate: [-1.6, 0, -4]}]}
  - {type: prism, material: green, spline: bezier, heights: [0, 1.2],
     contours: [[[-1, -1], [-0.3, -1.4], [0.3, -1.4], [1, -1], [1, -1], [1.4, -0.3], [1.4, 0.3], [1, 1],
                 [1, 1], [0.3, 1.4], [-0.3, 1.4], [-1, 1], [-1, 1], [-1.4, 0.3], [-1.4, -0.3], [-1, -1]],
                [[-0.4, 0], [-0.4, 0.5], [0.4, 0.5], [0.4, 0], [0.4, 0], [0.4, -0.5], [-0.4, -0.5], [-0.4, 0]]],
     transform: [{translate: [2, 0, -2.5]}]}
  - {type: prism, material: orange, sweep: conic, heights: [0.3, 1.2],
     contours: [[[-1, -1], [1, -1], [1, 1], [-1, 1]]], transform: [{translate: [-3.2, 0, 2.4]}]}
  - {type: prism, material: violet, spline: quadratic, sweep: conic, heights: [0, 1],
     contours: [[[-1, 1], [-1, -1], [1, -1], [1, 1], [-1, 1], [-1, -1]]],
     transform: [{rotate: [180, 0, 0]}, {translate: [3.6, 1, 2.4]}]}
  - type: csg
    operation: difference
    material: pink
    transform: [{translate: [0.3, 0, 2.4]}]
    children:
      - {type: box, corner1: [-0.8, 0, -0.8], corner2: [0.8, 1.2, 0.8]}
      - {type: prism, spline: quadratic, heights: [-0.1, 1.3],
         contours: [[[-0.4, 0.4], [-0.4, -0.4], [0.4, -0.4], [0.3, 0.5], [-0.4, 0.4], [-0.4, -0.4]]],
         transform: [{rotate: [0, 20, 0]}]}
lights: [{type: point, position: [-5, 10, 6], intensity: 1}, {type: point, position: [6, 5, 3], intensity: 0.4}]
