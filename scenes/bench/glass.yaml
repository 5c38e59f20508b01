# Benchmark, glass: a 6x4 grid of Fresnel glass (hall material, ior 1.5, tinted Beer–Lambert
# absorption) with a glass slab and a mirror behind, over a checker floor, two lights. Nearly
# every camera ray refracts several times and every shadow ray crosses glass: the scene that
# prices the medium stack, exact Fresnel and transmissive shadows.
glint: 1
image: {resolution: [960, 540]}
camera: {position: [0, 3.2, -7.5], look_at: [0, 0.6, 0], fov: 40}
background: [0.55, 0.65, 0.8]
integrator: {type: whitted, max_depth: 8, ambient: [0.05, 0.05, 0.05]}
quality: {}
materials:
  floor: {type: hall, preset: plastic, specular: 0.2, color: {type: checker, size: 0.5, color1: [0.85, 0.85, 0.8], color2: [0.1, 0.12, 0.15]}}
  clear: {type: hall, preset: glass, ior: 1.5, transmittance: [0.9, 0.97, 0.93]}
  amber: {type: hall, preset: glass, ior: 1.55, transmittance: [0.95, 0.7, 0.35]}
  flint: {type: hall, preset: glass, ior: 1.7, transmittance: [0.8, 0.85, 0.97]}
  mirror: {type: hall, preset: mirror}
shapes:
  - {type: plane, normal: [0, 1, 0], material: floor}
  - type: mesh
    material: clear
    vertices: [[-3.5, 0, 2.5], [3.5, 0, 2.5], [3.5, 2.2, 2.5], [-3.5, 2.2, 2.5], [-3.5, 0, 2.8], [3.5, 0, 2.8], [3.5, 2.2, 2.8], [-3.5, 2.2, 2.8]]
    triangles: [[0, 2, 1], [0, 3, 2], [4, 5, 6], [4, 6, 7], [0, 1, 5], [0, 5, 4], [3, 7, 6], [3, 6, 2], [0, 4, 7], [0, 7, 3], [1, 2, 6], [1, 6, 5]]
  - type: polygon
    material: mirror
    vertices: [[-4, 0, 4], [4, 0, 4], [4, 3, 4], [-4, 3, 4]]
  - {type: sphere, center: [-2.75, 0.45, -1.50], radius: 0.45, material: clear}
  - {type: sphere, center: [-1.65, 0.38, -1.50], radius: 0.38, material: amber}
  - {type: sphere, center: [-0.55, 0.45, -1.50], radius: 0.45, material: flint}
  - {type: sphere, center: [0.55, 0.38, -1.50], radius: 0.38, material: clear}
  - {type: sphere, center: [1.65, 0.45, -1.50], radius: 0.45, material: amber}
  - {type: sphere, center: [2.75, 0.38, -1.50], radius: 0.38, material: flint}
  - {type: sphere, center: [-2.75, 0.38, -0.40], radius: 0.38, material: clear}
  - {type: sphere, center: [-1.65, 0.45, -0.40], radius: 0.45, material: amber}
  - {type: sphere, center: [-0.55, 0.38, -0.40], radius: 0.38, material: flint}
  - {type: sphere, center: [0.55, 0.45, -0.40], radius: 0.45, material: clear}
  - {type: sphere, center: [1.65, 0.38, -0.40], radius: 0.38, material: amber}
  - {type: sphere, center: [2.75, 0.45, -0.40], radius: 0.45, material: flint}
  - {type: sphere, center: [-2.75, 0.45, 0.70], radius: 0.45, material: clear}
  - {type: sphere, center: [-1.65, 0.38, 0.70], radius: 0.38, material: amber}
  - {type: sphere, center: [-0.55, 0.45, 0.70], radius: 0.45, material: flint}
  - {type: sphere, center: [0.55, 0.38, 0.70], radius: 0.38, material: clear}
  - {type: sphere, center: [1.65, 0.45, 0.70], radius: 0.45, material: amber}
  - {type: sphere, center: [2.75, 0.38, 0.70], radius: 0.38, material: flint}
  - {type: sphere, center: [-2.75, 0.38, 1.80], radius: 0.38, material: clear}
  - {type: sphere, center: [-1.65, 0.45, 1.80], radius: 0.45, material: amber}
  - {type: sphere, center: [-0.55, 0.38, 1.80], radius: 0.38, material: flint}
  - {type: sphere, center: [0.55, 0.45, 1.80], radius: 0.45, material: clear}
  - {type: sphere, center: [1.65, 0.38, 1.80], radius: 0.38, material: amber}
  - {type: sphere, center: [2.75, 0.45, 1.80], radius: 0.45, material: flint}
lights:
  - {type: point, position: [5, 8, -6], intensity: 60, falloff: inverse_square}
  - {type: point, position: [-6, 6, -3], intensity: 30, falloff: inverse_square}
