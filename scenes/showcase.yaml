# Showcase of real assets: a glTF 2.0 model (scenes/assets/gltf_showcase.glb, written by
# tools/make_gltf_assets.py) with its own camera, lights and materials — gold sphere, textured
# crate, tinted glass slab whose KHR_materials_volume attenuation becomes Beer–Lambert T^Δ — plus
# a Catmull–Clark subdivision surface refined by OpenSubdiv (a rounded cube whose top keeps one
# infinitely sharp crease loop), and a glint glass sphere with red absorption. The glTF ground is
# overridden by name with a checker floor. See docs/gltf.md and docs/subdivision.md.
glint: 1

image:
  resolution: [800, 450]
  spp: 4

camera: {gltf: Camera}
background: [0.35, 0.45, 0.6]

integrator: {type: whitted, max_depth: 8, ambient: [0.06, 0.06, 0.08]}

materials:
  floor:
    type: hall
    preset: plastic
    specular: 0.4
    exponent: 40
    color: {type: checker, size: 0.75, color1: [0.8, 0.78, 0.74], color2: [0.15, 0.15, 0.17]}
  red_glass: {type: hall, preset: glass, ior: 1.5, transmittance: [0.9, 0.35, 0.3]}
  teal: {type: hall, preset: plastic, specular: 0.3, color: [0.1, 0.5, 0.45]}

shapes:
  - type: gltf
    file: assets/gltf_showcase.glb
    materials: {Ground: floor}
  - {type: sphere, center: [0.4, 0.45, 2.6], radius: 0.45, material: red_glass}
  # A cube cage, vertex 4x + 2y + z at (±1, ±1, ±1); the top face's four edges are creased.
  - type: mesh
    material: teal
    transform: [{scale: 0.42}, {rotate: [0, 30, 0]}, {translate: [-1.3, 0.36, 2.7]}]
    vertices: [[-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1], [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1]]
    faces: [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    subdivision: {scheme: catmull-clark, level: 5}
    creases:
      - {edge: [2, 3], sharpness: 10}
      - {edge: [3, 7], sharpness: 10}
      - {edge: [7, 6], sharpness: 10}
      - {edge: [6, 2], sharpness: 10}
