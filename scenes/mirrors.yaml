# Showcase: two facing mirrors (Whitted's recursion to depth 24) with a sphere between them; the
# images fade because each mirror reflects 85 % and the adaptive cut-off prunes the weak tail.
glint: 1

image:
  resolution: [800, 450]
  spp: 4

camera: {position: [1.2, 1.5, 1.7], look_at: [-0.5, 1.0, -2.0], fov: 60}
background: [0.02, 0.02, 0.03]

integrator: {type: whitted, max_depth: 24, adc_bailout: 0.002, ambient: 0.06}

materials:
  mirror: {type: hall, preset: mirror, reflectance: 0.85}
  frame: {type: hall, preset: plastic, color: [0.25, 0.15, 0.08]}
  floor:
    type: hall
    color: {type: checker, size: 0.5, color1: [0.75, 0.75, 0.75], color2: [0.2, 0.25, 0.35]}
  red: {type: hall, preset: plastic, color: [0.8, 0.12, 0.1], exponent: 80}
  gold: {type: hall, preset: metal, eta: [0.18, 0.42, 1.37], k: [3.42, 2.35, 1.77]}

shapes:
  - {type: plane, point: [0, 0, 0], normal: [0, 1, 0], material: floor}
  - {type: polygon, material: mirror, vertices: [[-2, 0.2, -2], [2, 0.2, -2], [2, 2.6, -2], [-2, 2.6, -2]]}
  - {type: polygon, material: mirror, vertices: [[-2, 0.2, 2], [-2, 2.6, 2], [2, 2.6, 2], [2, 0.2, 2]]}
  - {type: sphere, center: [0, 0.7, 0], radius: 0.7, material: red}
  - {type: sphere, center: [1.1, 0.35, -0.8], radius: 0.35, material: gold}

lights:
  - {type: point, position: [0, 3.5, 0.5], intensity: [0.9, 0.85, 0.8]}
  - {type: spot, position: [2.5, 3, 1], point_at: [0, 0.7, 0], radius: 12, falloff: 25, intensity: 0.5}
