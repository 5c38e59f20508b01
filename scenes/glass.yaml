# Showcase: glass spheres with coloured absorption (Beer–Lambert), a mirror, a gold (conductor
# Fresnel) and a plastic sphere over a checker floor; point, spot and back lights, ambient light:
# all six terms of Hall's model are visible (the back light's transmitted highlights included).
glint: 1

image:
  resolution: [800, 450]
  spp: 4

camera: {position: [0, 2.2, 7.5], look_at: [0, 0.8, 0], fov: 38}
background: [0.35, 0.45, 0.6]

integrator: {type: whitted, max_depth: 8, ambient: [0.08, 0.08, 0.1]}

materials:
  floor:
    type: hall
    preset: plastic
    specular: 0.5
    exponent: 40
    color: {type: checker, size: 0.75, color1: [0.8, 0.78, 0.74], color2: [0.12, 0.12, 0.14]}
  red_glass: {type: hall, preset: glass, ior: 1.5, transmittance: [0.9, 0.35, 0.3], transmission_exponent: 150}
  green_glass: {type: hall, preset: glass, ior: 1.33, transmittance: [0.55, 0.9, 0.6]}
  mirror: {type: hall, preset: mirror, reflectance: [0.9, 0.9, 0.9]}
  gold: {type: hall, preset: metal, eta: [0.18, 0.42, 1.37], k: [3.42, 2.35, 1.77]}
  blue_plastic: {type: hall, preset: plastic, color: [0.1, 0.2, 0.7]}

shapes:
  - {type: plane, point: [0, 0, 0], normal: [0, 1, 0], material: floor}
  - {type: sphere, center: [-1.9, 0.9, 0.2], radius: 0.9, material: red_glass}
  - {type: sphere, center: [0.1, 0.75, 1.1], radius: 0.75, material: green_glass}
  - {type: sphere, center: [1.9, 0.9, -0.2], radius: 0.9, material: gold}
  - {type: sphere, center: [-0.6, 1.2, -2.2], radius: 1.2, material: mirror}
  - {type: sphere, center: [1.2, 0.4, 1.9], radius: 0.4, material: blue_plastic}

lights:
  - {type: point, position: [-4, 7, 5], intensity: [0.85, 0.85, 0.8]}
  - {type: spot, position: [4, 6, 4], point_at: [1.5, 0, 0.5], radius: 18, falloff: 30, intensity: [0.5, 0.45, 0.4]}
  # Behind the glass as seen from the camera: its transmitted highlights show through the spheres.
  - {type: point, position: [-3.4, 0.6, -5.5], intensity: [0.8, 0.8, 0.9]}
