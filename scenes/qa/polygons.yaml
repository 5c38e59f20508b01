# QA: polygons, convex and concave (an L and a star), on a plane.
glint: 1
image: {resolution: [160, 120]}
camera: {position: [0, 4, 4], look_at: [0, 0, 0], fov: 45}
integrator: {ambient: 1}
materials:
  a: {type: povray, pigment: [0.9, 0.5, 0.1]}
  b: {type: povray, pigment: [0.1, 0.5, 0.9]}
  floor: {type: povray, pigment: 0.6}
shapes:
  - {type: plane, material: floor}
  - {type: polygon, material: a, vertices: [[-2, 0.01, -1], [-0.5, 0.01, -1], [-0.5, 0.01, -0.4], [-1.4, 0.01, -0.4], [-1.4, 0.01, 1], [-2, 0.01, 1]]}
  - {type: polygon, material: b, vertices: [[1, 0.3, -1], [1.25, 0.3, -0.35], [1.95, 0.3, -0.3], [1.4, 0.3, 0.1], [1.6, 0.3, 0.8], [1, 0.3, 0.4], [0.4, 0.3, 0.8], [0.6, 0.3, 0.1], [0.05, 0.3, -0.3], [0.75, 0.3, -0.35]]}
lights: [{type: point, position: [2, 5, 3], intensity: 1}]
