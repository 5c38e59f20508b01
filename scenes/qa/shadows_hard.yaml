# QA: hard shadows of a sphere, a box mesh and a polygon from two point lights.
glint: 1
image: {resolution: [160, 120]}
camera: {position: [0, 4, 7], look_at: [0, 0.5, 0], fov: 45}
materials:
  floor: {type: povray, pigment: 0.9, ambient: 0, diffuse: 0.8}
  a: {type: povray, pigment: [0.9, 0.6, 0.2], ambient: 0}
shapes:
  - {type: plane, material: floor}
  - {type: sphere, center: [-1.5, 0.7, 0], radius: 0.7, material: a}
  - {type: polygon, material: a, vertices: [[0.5, 0.1, 1], [2, 0.1, 1], [2, 1.5, 1], [0.5, 1.5, 1]]}
lights:
  - {type: point, position: [3, 6, 3], intensity: 0.7}
  - {type: point, position: [-4, 5, 2], intensity: 0.5}
