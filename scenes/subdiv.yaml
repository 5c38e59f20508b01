# Subdivision surfaces (OpenSubdiv): a Catmull–Clark bar whose right end keeps sharp edges (an
# infinitely sharp crease loop) and whose middle ring is semi-sharp (sharpness 2), the left end
# rounding off smoothly; a Loop-subdivided octahedron, its level chosen adaptively from the camera.
# Shading uses the limit surface's normals, so the refined triangles shade smoothly.
glint: 1

image:
  resolution: [800, 450]
  spp: 4

camera: {position: [0, 2.6, 6.5], look_at: [0, 0.6, 0], fov: 38}
background: [0.35, 0.45, 0.6]

integrator: {type: whitted, max_depth: 4, ambient: [0.06, 0.06, 0.08]}

materials:
  floor:
    type: hall
    preset: plastic
    specular: 0.3
    color: {type: checker, size: 0.75, color1: [0.8, 0.78, 0.74], color2: [0.15, 0.15, 0.17]}
  red_plastic: {type: hall, preset: plastic, specular: 0.25, color: [0.75, 0.12, 0.08]}
  gold: {type: hall, preset: metal, eta: [0.18, 0.42, 1.37], k: [3.42, 2.35, 1.77]}

shapes:
  - {type: plane, point: [0, 0, 0], normal: [0, 1, 0], material: floor}

  # The bar: two unit cubes side by side, x in [-1, 1], y in [0, 1], z in [-0.5, 0.5];
  # vertex 4 i + 2 j + k is at x = i − 1, y = j, z = k − 0.5.
  - type: mesh
    material: red_plastic
    transform: [{scale: [1.3, 1.3, 1.3]}, {rotate: [0, -20, 0]}, {translate: [-0.9, 0, 0]}]
    vertices: [[-1, 0, -0.5], [-1, 0, 0.5], [-1, 1, -0.5], [-1, 1, 0.5],
               [0, 0, -0.5], [0, 0, 0.5], [0, 1, -0.5], [0, 1, 0.5],
               [1, 0, -0.5], [1, 0, 0.5], [1, 1, -0.5], [1, 1, 0.5]]
    faces: [[0, 1, 3, 2], [8, 10, 11, 9],
            [0, 4, 5, 1], [2, 3, 7, 6], [1, 5, 7, 3], [0, 2, 6, 4],
            [4, 8, 9, 5], [6, 7, 11, 10], [5, 9, 11, 7], [4, 6, 10, 8]]
    subdivision: {scheme: catmull-clark, level: 4}
    creases:
      - {edge: [8, 10], sharpness: 10}
      - {edge: [10, 11], sharpness: 10}
      - {edge: [11, 9], sharpness: 10}
      - {edge: [9, 8], sharpness: 10}
      - {edge: [4, 5], sharpness: 2}
      - {edge: [5, 7], sharpness: 2}
      - {edge: [7, 6], sharpness: 2}
      - {edge: [6, 4], sharpness: 2}

  # An octahedron refined with Loop's scheme until cage edges, halved per level, are below 2 px.
  - type: mesh
    material: gold
    transform: [{scale: [0.7, 0.9, 0.7]}, {translate: [1.6, 0.9, 0.4]}]
    vertices: [[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]]
    faces: [[0, 2, 4], [2, 1, 4], [1, 3, 4], [3, 0, 4], [2, 0, 5], [1, 2, 5], [3, 1, 5], [0, 3, 5]]
    subdivision: {scheme: loop, adaptive: {pixel_tolerance: 2}}

lights:
  - {type: point, position: [-4, 7, 5], intensity: [0.85, 0.85, 0.8]}
  - {type: point, position: [5, 4, 3], intensity: [0.35, 0.35, 0.4]}
