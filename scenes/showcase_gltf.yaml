# Showcase: a glTF 2.0 model (scenes/assets/gltf_showcase.glb, written by
# tools/make_gltf_assets.py) with its camera, lights and materials — a smooth gold sphere, a
# textured crate, a tinted glass slab (KHR_materials_volume attenuation) — placed next to a glint
# glass sphere with Beer–Lambert absorption; the glTF ground is overridden by name with a
# checker floor. See docs/gltf.md.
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

shapes:
  - type: gltf
    file: assets/gltf_showcase.glb
    materials: {Ground: floor}
  - {type: sphere, center: [0.4, 0.45, 2.6], radius: 0.45, material: red_glass}
