# QA: POV-Ray's warps as the `warps` texture parameter: a checker floor repeated with an offset
# and a mirror, onion rings pushed by a repeated black hole and pulled by an inverse one, the
# manual's spherical and cylindrical hexagons (§3.4.7.5.5.7), a cube wrapped by the cubic warp,
# a ball coloured from the plane y = 0.5, and a transform between two warps.
glint: 1
image: {resolution: [160, 120]}
camera: {position: [0, 3, 9], look_at: [0, 0.6, 0], fov: 38}
background: [0.2, 0.25, 0.3]
integrator: {ambient: 1, max_depth: 5}
materials:
  floor:
    type: povray
    pigment: {type: checker, filter: point, color1: [0.9, 0.8, 0.6], color2: [0.3, 0.2, 0.1],
              warps: [{type: transform, transform: [{scale: 0.4}]},
                      {type: repeat, direction: [1.5, 0, 0], offset: [0, 0, 0.27], flip: [0, 0, 1]}]}
  wall:
    type: povray
    pigment: {type: onion, color_map: [[0, [0.1, 0.3, 0.6]], [0.5, [0.9, 0.9, 1]], [1, [0.1, 0.3, 0.6]]],
              warps: [{type: transform, transform: [{scale: 0.35}]},
                      {type: black_hole, center: [0.6, 0.6, 0], radius: 0.5, strength: 1.5, repeat: [1.2, 1.2, 0]},
                      {type: black_hole, center: [-2.5, 3, 0], radius: 1.2, falloff: 1, inverse: true}]}
  globe:
    type: povray
    pigment: {type: hexagon, color1: [1, 0.3, 0.2], color2: [1, 0.9, 0.3], color3: [0.2, 0.4, 1],
              warps: [{type: transform, transform: [{scale: [0.0159154943, 0.00795774715, 0.1]}]},
                      {type: spherical, orientation: [0, 1, 0], dist_exp: 1}],
              transform: [{translate: [-2.6, 1, 0]}]}
  drum:
    type: povray
    pigment: {type: hexagon, color1: [1, 0.3, 0.2], color2: [1, 0.9, 0.3], color3: [0.2, 0.4, 1],
              warps: [{type: transform, transform: [{scale: [0.0159154943, 0.1, 0.1]}]},
                      {type: cylindrical, orientation: [0, 1, 0], dist_exp: 1}]}
  cube:
    type: povray
    pigment: {type: gradient, direction: [1, 0, 0], frequency: 4,
              color_map: [[0, [0.9, 0.2, 0.2]], [1, [0.2, 0.9, 0.2]]],
              warps: [{type: cubic}, {type: transform, transform: [{rotate: [20, 35, 0]}]}],
              transform: [{translate: [-1.1, 0.5, 2.2]}]}
  ball:
    type: povray
    pigment: {type: checker, filter: point, color1: 0.95, color2: [0.1, 0.5, 0.3],
              warps: [{type: transform, transform: [{scale: 0.2}]},
                      {type: planar, normal: [0, 1, 0], distance: 0.5},
                      {type: transform, transform: [{rotate: [0, 30, 0]}]}]}
shapes:
  - {type: plane, material: floor}
  - {type: plane, normal: [0, 0, 1], material: wall, transform: [{translate: [0, 0, -4]}]}
  - {type: sphere, center: [-2.6, 1, 0], radius: 1, material: globe}
  - {type: cylinder, base: [0, 0, 0], cap: [0, 2, 0], radius: 0.8, material: drum}
  - {type: box, corner1: [-0.5, -0.5, -0.5], corner2: [0.5, 0.5, 0.5], material: cube,
     transform: [{rotate: [20, 35, 0]}, {translate: [-1.1, 0.5, 2.2]}]}
  - {type: sphere, center: [1.2, 0.55, 2.3], radius: 0.55, material: ball}
lights: [{type: point, position: [-4, 9, 8], intensity: 0.9}]
