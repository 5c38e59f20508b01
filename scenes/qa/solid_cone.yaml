# QA: analytic cones — truncated and capped, pointed (cap radius 0), and open and tipped over.
glint: 1
image: {resolution: [160, 120]}
camera: {position: [1, 3.5, 6], look_at: [0, 0.7, 0], fov: 50}
integrator: {ambient: 1}
materials:
  floor: {type: povray, pigment: [0.8, 0.8, 0.7]}
  red: {type: povray, pigment: [0.9, 0.3, 0.2], phong: 0.6, phong_size: 40}
  blue: {type: povray, pigment: [0.3, 0.4, 0.9], specular: 0.5, roughness: 0.02}
  green: {type: povray, pigment: [0.3, 0.8, 0.3]}
shapes:
  - {type: plane, normal: [0, 1, 0], material: floor}
  - {type: cone, base: [-2, 0, -0.5], base_radius: 0.8, cap: [-2, 1.5, -0.5], cap_radius: 0.3, material: red}
  - {type: cone, base: [0, 0, 0], base_radius: 0.7, cap: [0, 2, 0], cap_radius: 0, material: green}
  - {type: cone, base: [1.2, 0.5, 1.2], base_radius: 0.5, cap: [2.4, 0.9, 0.4], cap_radius: 0.15, open: true, material: blue}
lights: [{type: point, position: [3, 6, 4], intensity: 1}]
