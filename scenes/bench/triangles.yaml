# Benchmark, triangles: bench.yaml with every sphere replaced by a Catmull–Clark cube refined
# to level 5 by OpenSubdiv (12,288 triangles each, 1,228,800 in all, every one its own Embree
# triangle: no instancing). Same camera, materials (povray), lights and trace level, so its
# cost against bench.yaml is the price of triangles over analytic spheres.
glint: 1
image: {resolution: [1280, 720]}
camera: {position: [0, 6, -12], look_at: [0, 0.4, 0], up: [0, 1, 0], fov: 35.98339777135764}
background: [0.5, 0.7, 1.0]
integrator: {type: whitted, max_depth: 7, ambient: 0}
quality: {}
materials:
  ground: {type: povray, pigment: {type: checker, color1: 0.1, color2: 0.8}, ambient: 0, diffuse: 0.8}
  mirror: {type: povray, pigment: 0.05, ambient: 0, diffuse: 0.1, reflection: 0.9, specular: 0.8, roughness: 0.002}
  glass: {type: povray, pigment: 1, filter: 0.95, ambient: 0, diffuse: 0, reflection: 0.05, specular: 0.8, roughness: 0.002, ior: 1.5, fade_distance: 0.8, fade_power: 1001, fade_color: [0.6, 0.9, 0.7]}
  d02: {type: povray, pigment: [0.2, 0.4, 0.9], ambient: 0, diffuse: 0.8, phong: 0.6, phong_size: 40}
  d05: {type: povray, pigment: [0.2, 0.55, 0.9], ambient: 0, diffuse: 0.8, phong: 0.6, phong_size: 40}
  d08: {type: povray, pigment: [0.2, 0.7, 0.9], ambient: 0, diffuse: 0.8, phong: 0.6, phong_size: 40}
  d11: {type: povray, pigment: [0.28, 0.35, 0.83], ambient: 0, diffuse: 0.8, phong: 0.6, phong_size: 40}
  d14: {type: povray, pigment: [0.28, 0.5, 0.83], ambient: 0, diffuse: 0.8, phong: 0.6, phong_size: 40}
  d17: {type: povray, pigment: [0.28, 0.65, 0.83], ambient: 0, diffuse: 0.8, phong: 0.6, phong_size: 40}
  d20: {type: povray, pigment: [0.36, 0.3, 0.76], ambient: 0, diffuse: 0.8, phong: 0.6, phong_size: 40}
  d23: {type: povray, pigment: [0.36, 0.45, 0.76], ambient: 0, diffuse: 0.8, phong: 0.6, phong_size: 40}
  d26: {type: povray, pigment: [0.36, 0.6, 0.76], ambient: 0, diffuse: 0.8, phong: 0.6, phong_size: 40}
  d29: {type: povray, pigment: [0.36, 0.75, 0.76], ambient: 0, diffuse: 0.8, phong: 0.6, phong_size: 40}
  d32: {type: povray, pigment: [0.44, 0.4, 0.69], ambient: 0, diffuse: 0.8, phong: 0.6, phong_size: 40}
  d35: {type: povray, pigment: [0.44, 0.55, 0.69], ambient: 0, diffuse: 0.8, phong: 0.6, phong_size: 40}
  d38: {type: povray, pigment: [0.44, 0.7, 0.69], ambient: 0, diffuse: 0.8, phong: 0.6, phong_size: 40}
  d41: {type: povray, pigment: [0.52, 0.35, 0.62], ambient: 0, diffuse: 0.8, phong: 0.6, phong_size: 40}
  d44: {type: povray, pigment: [0.52, 0.5, 0.62], ambient: 0, diffuse: 0.8, phong: 0.6, phong_size: 40}
  d47: {type: povray, pigment: [0.52, 0.65, 0.62], ambient: 0, diffuse: 0.8, phong: 0.6, phong_size: 40}
  d50: {type: povray, pigment: [0.6, 0.3, 0.55], ambient: 0, diffuse: 0.8, phong: 0.6, phong_size: 40}
  d53: {type: povray, pigment: [0.6, 0.45, 0.55], ambient: 0, diffuse: 0.8, phong: 0.6, phong_size: 40}
  d56: {type: povray, pigment: [0.6, 0.6, 0.55], ambient: 0, diffuse: 0.8, phong: 0.6, phong_size: 40}
  d59: {type: povray, pigment: [0.6, 0.75, 0.55], ambient: 0, diffuse: 0.8, phong: 0.6, phong_size: 40}
  d62: {type: povray, pigment: [0.68, 0.4, 0.48], ambient: 0, diffuse: 0.8, phong: 0.6, phong_size: 40}
  d65: {type: povray, pigment: [0.68, 0.55, 0.48], ambient: 0, diffuse: 0.8, phong: 0.6, phong_size: 40}
  d68: {type: povray, pigment: [0.68, 0.7, 0.48], ambient: 0, diffuse: 0.8, phong: 0.6, phong_size: 40}
  d71: {type: povray, pigment: [0.76, 0.35, 0.41], ambient: 0, diffuse: 0.8, phong: 0.6, phong_size: 40}
  d74: {type: povray, pigment: [0.76, 0.5, 0.41], ambient: 0, diffuse: 0.8, phong: 0.6, phong_size: 40}
  d77: {type: povray, pigment: [0.76, 0.65, 0.41], ambient: 0, diffuse: 0.8, phong: 0.6, phong_size: 40}
  d80: {type: povray, pigment: [0.84, 0.3, 0.34], ambient: 0, diffuse: 0.8, phong: 0.6, phong_size: 40}
  d83: {type: povray, pigment: [0.84, 0.45, 0.34], ambient: 0, diffuse: 0.8, phong: 0.6, phong_size: 40}
  d86: {type: povray, pigment: [0.84, 0.6, 0.34], ambient: 0, diffuse: 0.8, phong: 0.6, phong_size: 40}
  d89: {type: povray, pigment: [0.84, 0.75, 0.34], ambient: 0, diffuse: 0.8, phong: 0.6, phong_size: 40}
  d92: {type: povray, pigment: [0.92, 0.4, 0.27], ambient: 0, diffuse: 0.8, phong: 0.6, phong_size: 40}
  d95: {type: povray, pigment: [0.92, 0.55, 0.27], ambient: 0, diffuse: 0.8, phong: 0.6, phong_size: 40}
  d98: {type: povray, pigment: [0.92, 0.7, 0.27], ambient: 0, diffuse: 0.8, phong: 0.6, phong_size: 40}
shapes:
  - {type: plane, normal: [0, 1, 0], material: ground}
  - type: mesh
    material: mirror
    transform: [{scale: 0.45}, {translate: [4.5, 0.4, -4.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: glass
    transform: [{scale: 0.45}, {translate: [4.5, 0.4, -3.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: d02
    transform: [{scale: 0.45}, {translate: [4.5, 0.4, -2.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: mirror
    transform: [{scale: 0.45}, {translate: [4.5, 0.4, -1.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: glass
    transform: [{scale: 0.45}, {translate: [4.5, 0.4, -0.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: d05
    transform: [{scale: 0.45}, {translate: [4.5, 0.4, 0.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: mirror
    transform: [{scale: 0.45}, {translate: [4.5, 0.4, 1.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: glass
    transform: [{scale: 0.45}, {translate: [4.5, 0.4, 2.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: d08
    transform: [{scale: 0.45}, {translate: [4.5, 0.4, 3.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: mirror
    transform: [{scale: 0.45}, {translate: [4.5, 0.4, 4.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: glass
    transform: [{scale: 0.45}, {translate: [3.5, 0.4, -4.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: d11
    transform: [{scale: 0.45}, {translate: [3.5, 0.4, -3.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: mirror
    transform: [{scale: 0.45}, {translate: [3.5, 0.4, -2.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: glass
    transform: [{scale: 0.45}, {translate: [3.5, 0.4, -1.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: d14
    transform: [{scale: 0.45}, {translate: [3.5, 0.4, -0.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: mirror
    transform: [{scale: 0.45}, {translate: [3.5, 0.4, 0.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: glass
    transform: [{scale: 0.45}, {translate: [3.5, 0.4, 1.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: d17
    transform: [{scale: 0.45}, {translate: [3.5, 0.4, 2.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: mirror
    transform: [{scale: 0.45}, {translate: [3.5, 0.4, 3.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: glass
    transform: [{scale: 0.45}, {translate: [3.5, 0.4, 4.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: d20
    transform: [{scale: 0.45}, {translate: [2.5, 0.4, -4.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: mirror
    transform: [{scale: 0.45}, {translate: [2.5, 0.4, -3.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: glass
    transform: [{scale: 0.45}, {translate: [2.5, 0.4, -2.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: d23
    transform: [{scale: 0.45}, {translate: [2.5, 0.4, -1.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: mirror
    transform: [{scale: 0.45}, {translate: [2.5, 0.4, -0.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: glass
    transform: [{scale: 0.45}, {translate: [2.5, 0.4, 0.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: d26
    transform: [{scale: 0.45}, {translate: [2.5, 0.4, 1.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: mirror
    transform: [{scale: 0.45}, {translate: [2.5, 0.4, 2.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: glass
    transform: [{scale: 0.45}, {translate: [2.5, 0.4, 3.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: d29
    transform: [{scale: 0.45}, {translate: [2.5, 0.4, 4.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: mirror
    transform: [{scale: 0.45}, {translate: [1.5, 0.4, -4.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: glass
    transform: [{scale: 0.45}, {translate: [1.5, 0.4, -3.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: d32
    transform: [{scale: 0.45}, {translate: [1.5, 0.4, -2.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: mirror
    transform: [{scale: 0.45}, {translate: [1.5, 0.4, -1.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: glass
    transform: [{scale: 0.45}, {translate: [1.5, 0.4, -0.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: d35
    transform: [{scale: 0.45}, {translate: [1.5, 0.4, 0.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: mirror
    transform: [{scale: 0.45}, {translate: [1.5, 0.4, 1.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: glass
    transform: [{scale: 0.45}, {translate: [1.5, 0.4, 2.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: d38
    transform: [{scale: 0.45}, {translate: [1.5, 0.4, 3.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: mirror
    transform: [{scale: 0.45}, {translate: [1.5, 0.4, 4.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: glass
    transform: [{scale: 0.45}, {translate: [0.5, 0.4, -4.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: d41
    transform: [{scale: 0.45}, {translate: [0.5, 0.4, -3.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: mirror
    transform: [{scale: 0.45}, {translate: [0.5, 0.4, -2.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: glass
    transform: [{scale: 0.45}, {translate: [0.5, 0.4, -1.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: d44
    transform: [{scale: 0.45}, {translate: [0.5, 0.4, -0.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: mirror
    transform: [{scale: 0.45}, {translate: [0.5, 0.4, 0.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: glass
    transform: [{scale: 0.45}, {translate: [0.5, 0.4, 1.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: d47
    transform: [{scale: 0.45}, {translate: [0.5, 0.4, 2.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: mirror
    transform: [{scale: 0.45}, {translate: [0.5, 0.4, 3.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: glass
    transform: [{scale: 0.45}, {translate: [0.5, 0.4, 4.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: d50
    transform: [{scale: 0.45}, {translate: [-0.5, 0.4, -4.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: mirror
    transform: [{scale: 0.45}, {translate: [-0.5, 0.4, -3.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: glass
    transform: [{scale: 0.45}, {translate: [-0.5, 0.4, -2.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: d53
    transform: [{scale: 0.45}, {translate: [-0.5, 0.4, -1.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: mirror
    transform: [{scale: 0.45}, {translate: [-0.5, 0.4, -0.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: glass
    transform: [{scale: 0.45}, {translate: [-0.5, 0.4, 0.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: d56
    transform: [{scale: 0.45}, {translate: [-0.5, 0.4, 1.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: mirror
    transform: [{scale: 0.45}, {translate: [-0.5, 0.4, 2.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: glass
    transform: [{scale: 0.45}, {translate: [-0.5, 0.4, 3.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: d59
    transform: [{scale: 0.45}, {translate: [-0.5, 0.4, 4.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: mirror
    transform: [{scale: 0.45}, {translate: [-1.5, 0.4, -4.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: glass
    transform: [{scale: 0.45}, {translate: [-1.5, 0.4, -3.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: d62
    transform: [{scale: 0.45}, {translate: [-1.5, 0.4, -2.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: mirror
    transform: [{scale: 0.45}, {translate: [-1.5, 0.4, -1.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: glass
    transform: [{scale: 0.45}, {translate: [-1.5, 0.4, -0.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: d65
    transform: [{scale: 0.45}, {translate: [-1.5, 0.4, 0.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: mirror
    transform: [{scale: 0.45}, {translate: [-1.5, 0.4, 1.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: glass
    transform: [{scale: 0.45}, {translate: [-1.5, 0.4, 2.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: d68
    transform: [{scale: 0.45}, {translate: [-1.5, 0.4, 3.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: mirror
    transform: [{scale: 0.45}, {translate: [-1.5, 0.4, 4.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: glass
    transform: [{scale: 0.45}, {translate: [-2.5, 0.4, -4.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: d71
    transform: [{scale: 0.45}, {translate: [-2.5, 0.4, -3.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: mirror
    transform: [{scale: 0.45}, {translate: [-2.5, 0.4, -2.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: glass
    transform: [{scale: 0.45}, {translate: [-2.5, 0.4, -1.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: d74
    transform: [{scale: 0.45}, {translate: [-2.5, 0.4, -0.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: mirror
    transform: [{scale: 0.45}, {translate: [-2.5, 0.4, 0.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: glass
    transform: [{scale: 0.45}, {translate: [-2.5, 0.4, 1.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: d77
    transform: [{scale: 0.45}, {translate: [-2.5, 0.4, 2.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: mirror
    transform: [{scale: 0.45}, {translate: [-2.5, 0.4, 3.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: glass
    transform: [{scale: 0.45}, {translate: [-2.5, 0.4, 4.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: d80
    transform: [{scale: 0.45}, {translate: [-3.5, 0.4, -4.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: mirror
    transform: [{scale: 0.45}, {translate: [-3.5, 0.4, -3.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: glass
    transform: [{scale: 0.45}, {translate: [-3.5, 0.4, -2.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: d83
    transform: [{scale: 0.45}, {translate: [-3.5, 0.4, -1.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: mirror
    transform: [{scale: 0.45}, {translate: [-3.5, 0.4, -0.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: glass
    transform: [{scale: 0.45}, {translate: [-3.5, 0.4, 0.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: d86
    transform: [{scale: 0.45}, {translate: [-3.5, 0.4, 1.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: mirror
    transform: [{scale: 0.45}, {translate: [-3.5, 0.4, 2.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: glass
    transform: [{scale: 0.45}, {translate: [-3.5, 0.4, 3.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: d89
    transform: [{scale: 0.45}, {translate: [-3.5, 0.4, 4.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: mirror
    transform: [{scale: 0.45}, {translate: [-4.5, 0.4, -4.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: glass
    transform: [{scale: 0.45}, {translate: [-4.5, 0.4, -3.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: d92
    transform: [{scale: 0.45}, {translate: [-4.5, 0.4, -2.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: mirror
    transform: [{scale: 0.45}, {translate: [-4.5, 0.4, -1.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: glass
    transform: [{scale: 0.45}, {translate: [-4.5, 0.4, -0.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: d95
    transform: [{scale: 0.45}, {translate: [-4.5, 0.4, 0.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: mirror
    transform: [{scale: 0.45}, {translate: [-4.5, 0.4, 1.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: glass
    transform: [{scale: 0.45}, {translate: [-4.5, 0.4, 2.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: d98
    transform: [{scale: 0.45}, {translate: [-4.5, 0.4, 3.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
  - type: mesh
    material: mirror
    transform: [{scale: 0.45}, {translate: [-4.5, 0.4, 4.5]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
lights:
  - {type: point, position: [8, 12, -10], intensity: 0.7}
  - {type: point, position: [-10, 9, -4], intensity: 0.6}
