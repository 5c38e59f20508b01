# Benchmark: the glint version of POV-Ray's bench.pov (shared/data): a checker plane, a 10x10
# grid of spheres (mirror / glass ior 1.5 with exponential fade / diffuse+phong), two point
# lights, max_trace_level 8 (max_depth 7), POV-Ray's camera (60° horizontal field of view).
# POV-Ray's camera is left-handed (+x to the right when looking down +z); glint's is
# right-handed, so the scene is mirrored in x to give the same image (which also swaps the
# checker colours: ⌊−x⌋ and ⌊x⌋ differ in parity).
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
  - {type: sphere, center: [4.5, 0.4, -4.5], radius: 0.4, material: mirror}
  - {type: sphere, center: [4.5, 0.4, -3.5], radius: 0.4, material: glass}
  - {type: sphere, center: [4.5, 0.4, -2.5], radius: 0.4, material: d02}
  - {type: sphere, center: [4.5, 0.4, -1.5], radius: 0.4, material: mirror}
  - {type: sphere, center: [4.5, 0.4, -0.5], radius: 0.4, material: glass}
  - {type: sphere, center: [4.5, 0.4, 0.5], radius: 0.4, material: d05}
  - {type: sphere, center: [4.5, 0.4, 1.5], radius: 0.4, material: mirror}
  - {type: sphere, center: [4.5, 0.4, 2.5], radius: 0.4, material: glass}
  - {type: sphere, center: [4.5, 0.4, 3.5], radius: 0.4, material: d08}
  - {type: sphere, center: [4.5, 0.4, 4.5], radius: 0.4, material: mirror}
  - {type: sphere, center: [3.5, 0.4, -4.5], radius: 0.4, material: glass}
  - {type: sphere, center: [3.5, 0.4, -3.5], radius: 0.4, material: d11}
  - {type: sphere, center: [3.5, 0.4, -2.5], radius: 0.4, material: mirror}
  - {type: sphere, center: [3.5, 0.4, -1.5], radius: 0.4, material: glass}
  - {type: sphere, center: [3.5, 0.4, -0.5], radius: 0.4, material: d14}
  - {type: sphere, center: [3.5, 0.4, 0.5], radius: 0.4, material: mirror}
  - {type: sphere, center: [3.5, 0.4, 1.5], radius: 0.4, material: glass}
  - {type: sphere, center: [3.5, 0.4, 2.5], radius: 0.4, material: d17}
  - {type: sphere, center: [3.5, 0.4, 3.5], radius: 0.4, material: mirror}
  - {type: sphere, center: [3.5, 0.4, 4.5], radius: 0.4, material: glass}
  - {type: sphere, center: [2.5, 0.4, -4.5], radius: 0.4, material: d20}
  - {type: sphere, center: [2.5, 0.4, -3.5], radius: 0.4, material: mirror}
  - {type: sphere, center: [2.5, 0.4, -2.5], radius: 0.4, material: glass}
  - {type: sphere, center: [2.5, 0.4, -1.5], radius: 0.4, material: d23}
  - {type: sphere, center: [2.5, 0.4, -0.5], radius: 0.4, material: mirror}
  - {type: sphere, center: [2.5, 0.4, 0.5], radius: 0.4, material: glass}
  - {type: sphere, center: [2.5, 0.4, 1.5], radius: 0.4, material: d26}
  - {type: sphere, center: [2.5, 0.4, 2.5], radius: 0.4, material: mirror}
  - {type: sphere, center: [2.5, 0.4, 3.5], radius: 0.4, material: glass}
  - {type: sphere, center: [2.5, 0.4, 4.5], radius: 0.4, material: d29}
  - {type: sphere, center: [1.5, 0.4, -4.5], radius: 0.4, material: mirror}
  - {type: sphere, center: [1.5, 0.4, -3.5], radius: 0.4, material: glass}
  - {type: sphere, center: [1.5, 0.4, -2.5], radius: 0.4, material: d32}
  - {type: sphere, center: [1.5, 0.4, -1.5], radius: 0.4, material: mirror}
  - {type: sphere, center: [1.5, 0.4, -0.5], radius: 0.4, material: glass}
  - {type: sphere, center: [1.5, 0.4, 0.5], radius: 0.4, material: d35}
  - {type: sphere, center: [1.5, 0.4, 1.5], radius: 0.4, material: mirror}
  - {type: sphere, center: [1.5, 0.4, 2.5], radius: 0.4, material: glass}
  - {type: sphere, center: [1.5, 0.4, 3.5], radius: 0.4, material: d38}
  - {type: sphere, center: [1.5, 0.4, 4.5], radius: 0.4, material: mirror}
  - {type: sphere, center: [0.5, 0.4, -4.5], radius: 0.4, material: glass}
  - {type: sphere, center: [0.5, 0.4, -3.5], radius: 0.4, material: d41}
  - {type: sphere, center: [0.5, 0.4, -2.5], radius: 0.4, material: mirror}
  - {type: sphere, center: [0.5, 0.4, -1.5], radius: 0.4, material: glass}
  - {type: sphere, center: [0.5, 0.4, -0.5], radius: 0.4, material: d44}
  - {type: sphere, center: [0.5, 0.4, 0.5], radius: 0.4, material: mirror}
  - {type: sphere, center: [0.5, 0.4, 1.5], radius: 0.4, material: glass}
  - {type: sphere, center: [0.5, 0.4, 2.5], radius: 0.4, material: d47}
  - {type: sphere, center: [0.5, 0.4, 3.5], radius: 0.4, material: mirror}
  - {type: sphere, center: [0.5, 0.4, 4.5], radius: 0.4, material: glass}
  - {type: sphere, center: [-0.5, 0.4, -4.5], radius: 0.4, material: d50}
  - {type: sphere, center: [-0.5, 0.4, -3.5], radius: 0.4, material: mirror}
  - {type: sphere, center: [-0.5, 0.4, -2.5], radius: 0.4, material: glass}
  - {type: sphere, center: [-0.5, 0.4, -1.5], radius: 0.4, material: d53}
  - {type: sphere, center: [-0.5, 0.4, -0.5], radius: 0.4, material: mirror}
  - {type: sphere, center: [-0.5, 0.4, 0.5], radius: 0.4, material: glass}
  - {type: sphere, center: [-0.5, 0.4, 1.5], radius: 0.4, material: d56}
  - {type: sphere, center: [-0.5, 0.4, 2.5], radius: 0.4, material: mirror}
  - {type: sphere, center: [-0.5, 0.4, 3.5], radius: 0.4, material: glass}
  - {type: sphere, center: [-0.5, 0.4, 4.5], radius: 0.4, material: d59}
  - {type: sphere, center: [-1.5, 0.4, -4.5], radius: 0.4, material: mirror}
  - {type: sphere, center: [-1.5, 0.4, -3.5], radius: 0.4, material: glass}
  - {type: sphere, center: [-1.5, 0.4, -2.5], radius: 0.4, material: d62}
  - {type: sphere, center: [-1.5, 0.4, -1.5], radius: 0.4, material: mirror}
  - {type: sphere, center: [-1.5, 0.4, -0.5], radius: 0.4, material: glass}
  - {type: sphere, center: [-1.5, 0.4, 0.5], radius: 0.4, material: d65}
  - {type: sphere, center: [-1.5, 0.4, 1.5], radius: 0.4, material: mirror}
  - {type: sphere, center: [-1.5, 0.4, 2.5], radius: 0.4, material: glass}
  - {type: sphere, center: [-1.5, 0.4, 3.5], radius: 0.4, material: d68}
  - {type: sphere, center: [-1.5, 0.4, 4.5], radius: 0.4, material: mirror}
  - {type: sphere, center: [-2.5, 0.4, -4.5], radius: 0.4, material: glass}
  - {type: sphere, center: [-2.5, 0.4, -3.5], radius: 0.4, material: d71}
  - {type: sphere, center: [-2.5, 0.4, -2.5], radius: 0.4, material: mirror}
  - {type: sphere, center: [-2.5, 0.4, -1.5], radius: 0.4, material: glass}
  - {type: sphere, center: [-2.5, 0.4, -0.5], radius: 0.4, material: d74}
  - {type: sphere, center: [-2.5, 0.4, 0.5], radius: 0.4, material: mirror}
  - {type: sphere, center: [-2.5, 0.4, 1.5], radius: 0.4, material: glass}
  - {type: sphere, center: [-2.5, 0.4, 2.5], radius: 0.4, material: d77}
  - {type: sphere, center: [-2.5, 0.4, 3.5], radius: 0.4, material: mirror}
  - {type: sphere, center: [-2.5, 0.4, 4.5], radius: 0.4, material: glass}
  - {type: sphere, center: [-3.5, 0.4, -4.5], radius: 0.4, material: d80}
  - {type: sphere, center: [-3.5, 0.4, -3.5], radius: 0.4, material: mirror}
  - {type: sphere, center: [-3.5, 0.4, -2.5], radius: 0.4, material: glass}
  - {type: sphere, center: [-3.5, 0.4, -1.5], radius: 0.4, material: d83}
  - {type: sphere, center: [-3.5, 0.4, -0.5], radius: 0.4, material: mirror}
  - {type: sphere, center: [-3.5, 0.4, 0.5], radius: 0.4, material: glass}
  - {type: sphere, center: [-3.5, 0.4, 1.5], radius: 0.4, material: d86}
  - {type: sphere, center: [-3.5, 0.4, 2.5], radius: 0.4, material: mirror}
  - {type: sphere, center: [-3.5, 0.4, 3.5], radius: 0.4, material: glass}
  - {type: sphere, center: [-3.5, 0.4, 4.5], radius: 0.4, material: d89}
  - {type: sphere, center: [-4.5, 0.4, -4.5], radius: 0.4, material: mirror}
  - {type: sphere, center: [-4.5, 0.4, -3.5], radius: 0.4, material: glass}
  - {type: sphere, center: [-4.5, 0.4, -2.5], radius: 0.4, material: d92}
  - {type: sphere, center: [-4.5, 0.4, -1.5], radius: 0.4, material: mirror}
  - {type: sphere, center: [-4.5, 0.4, -0.5], radius: 0.4, material: glass}
  - {type: sphere, center: [-4.5, 0.4, 0.5], radius: 0.4, material: d95}
  - {type: sphere, center: [-4.5, 0.4, 1.5], radius: 0.4, material: mirror}
  - {type: sphere, center: [-4.5, 0.4, 2.5], radius: 0.4, material: glass}
  - {type: sphere, center: [-4.5, 0.4, 3.5], radius: 0.4, material: d98}
  - {type: sphere, center: [-4.5, 0.4, 4.5], radius: 0.4, material: mirror}
lights:
  - {type: point, position: [8, 12, -10], intensity: 0.7}
  - {type: point, position: [-10, 9, -4], intensity: 0.6}
