# Showcase: a dielectric at grazing angles. A large glass pane (ior 1.5) lies over a checker
# floor; looking across it, the exact Fresnel term turns it from transparent (4 % reflected
# head-on) into a mirror of the sky near grazing incidence.
glint: 1

image:
  resolution: [800, 450]
  spp: 4

camera: {position: [0, 1.2, 6], look_at: [0, 0.2, -6], fov: 45}
background: [0.5, 0.62, 0.85]

integrator: {type: whitted, max_depth: 6, ambient: 0.1}

materials:
  floor:
    type: hall
    color: {type: checker, size: 0.6, color1: [0.85, 0.8, 0.7], color2: [0.15, 0.15, 0.18]}
  pane: {type: hall, preset: glass, ior: 1.5, transmittance: [0.97, 0.99, 0.98]}
  ball: {type: hall, preset: plastic, color: [0.9, 0.5, 0.1]}

shapes:
  - {type: plane, point: [0, 0, 0], normal: [0, 1, 0], material: floor}
  - {type: polygon, material: pane, vertices: [[-6, 0.3, 5], [6, 0.3, 5], [6, 0.3, -30], [-6, 0.3, -30]]}
  - {type: polygon, material: pane, vertices: [[-6, 0.25, 5], [-6, 0.25, -30], [6, 0.25, -30], [6, 0.25, 5]]}
  - {type: sphere, center: [1.5, 1.3, -4], radius: 1, material: ball}

lights:
  - {type: directional, direction: [-0.4, -1, -0.6], intensity: [1, 0.97, 0.9]}
