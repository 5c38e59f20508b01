# QA: polynomial solids — an ellipsoid quadric, an hourglass (hyperboloid quadric ∩ box), a paraboloid cup (shapes.inc Paraboloid_Y ∩ box, minus a smaller one), the manual's quartic torus scaled and tilted, and the cubic monkey saddle y = x³ − 3xz² inside a sphere.
glint: 1
image: {resolution: [160, 120]}
camera: {position: [0.5, 4.5, 8], look_at: [0, 0.5, 0], fov: 55}
integrator: {ambient: 1}
materials:
  floor: {type: povray, pigment: [0.8, 0.8, 0.7]}
  red: {type: povray, pigment: [0.9, 0.3, 0.2], phong: 0.6, phong_size: 40}
  blue: {type: povray, pigment: [0.3, 0.4, 0.9], specular: 0.5, roughness: 0.02}
  green: {type: povray, pigment: [0.3, 0.8, 0.3]}
  gold: {type: povray, pigment: [0.9, 0.7, 0.2], phong: 0.4}
  violet: {type: povray, pigment: [0.6, 0.3, 0.8]}
shapes:
  - {type: plane, normal: [0, 1, 0], material: floor}
  - {type: quadric, coefficients: [1, 4, 2, 0.5, 0, 0, 0, 0, 0, -0.5], material: red, transform: [{translate: [-2.1, 0.4, -0.6]}]}
  - type: csg
    operation: intersection
    material: blue
    transform: [{translate: [-0.6, 0.7, -1.2]}]
    children:
      - {type: quadric, coefficients: [1, -0.6, 1, 0, 0, 0, 0, 0, 0, -0.12]}
      - {type: box, corner1: [-1, -0.7, -1], corner2: [1, 0.7, 1]}
  - type: csg
    operation: difference
    material: green
    transform: [{translate: [1.9, 0.02, -0.4]}]
    children:
      - type: csg
        operation: intersection
        children:
          - {type: quadric, coefficients: [1, 0, 1, 0, 0, 0, 0, -1, 0, 0]}
          - {type: box, corner1: [-1, 0, -1], corner2: [1, 0.8, 1]}
      - {type: quadric, coefficients: [1, 0, 1, 0, 0, 0, 0, -1, 0, 0.1]}
  - {type: poly, order: 4, coefficients: [1, 0, 0, 0, 2, 0, 0, 2, 0, -104, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 2, 0, 56, 0, 0, 0, 0, 1, 0, -104, 0, 784], material: gold, transform: [{scale: 0.1}, {rotate: [50, 0, 0]}, {translate: [0.3, 0.75, 0.9]}]}
  - type: csg
    operation: intersection
    material: violet
    transform: [{translate: [-1.4, 0.7, 1.3]}]
    children:
      - {type: poly, order: 3, coefficients: [1, 0, 0, 0, 0, 0, 0, -3, 0, 0, 0, 0, 0, 0, 0, -1, 0, 0, 0, 0]}
      - {type: sphere, radius: 0.6}
lights: [{type: point, position: [3, 6, 4], intensity: 1}]
