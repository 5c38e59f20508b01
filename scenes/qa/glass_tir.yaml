# QA: glass (Fresnel reflection, conserve_energy, ior 1.5) with total internal reflection inside a slab seen at a steep angle.
glint: 1
image: {resolution: [160, 120]}
camera: {position: [0, 3, 4], look_at: [0, 0, 0], fov: 45}
background: [0.5, 0.6, 0.8]
integrator: {ambient: 1, max_depth: 9}
materials:
  glass: {type: povray, pigment: 1, transmit: 1, ambient: 0, diffuse: 0, reflection: 1, fresnel: true, conserve_energy: true, ior: 1.5}
  floor: {type: povray, pigment: {type: checker, size: 0.4, color1: 0.9, color2: [0.1, 0.2, 0.5]}}
shapes:
  - {type: plane, material: floor}
  - type: mesh
    material: glass
    vertices: [[-1.5, 0.2, -1], [1.5, 0.2, -1], [1.5, 0.2, 1], [-1.5, 0.2, 1], [-1.5, 0.8, -1], [1.5, 0.8, -1], [1.5, 0.8, 1], [-1.5, 0.8, 1]]
    triangles: [[0, 2, 1], [0, 3, 2], [4, 5, 6], [4, 6, 7], [0, 1, 5], [0, 5, 4], [3, 7, 6], [3, 6, 2], [0, 4, 7], [0, 7, 3], [1, 2, 6], [1, 6, 5]]
lights: [{type: point, position: [2, 6, 3], intensity: 1}]
