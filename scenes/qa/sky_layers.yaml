# QA: a layered sky (POV-Ray's sky_sphere with three pigments): a gradient at the bottom, a filtering and transmitting checker over it, a transmitting radial on top, seen directly and in a mirror sphere.
glint: 1
image: {resolution: [160, 120]}
camera: {position: [0, 1.2, -5], look_at: [0, 1.6, 0], fov: 60}
background: [0.1, 0.15, 0.3]
integrator: {ambient: 1}
sky:
  type: sky_layers
  background: [0.1, 0.15, 0.3]
  layers:
    - [0, {type: povray_layer, pigment: {type: gradient, direction: [0, 1, 0],
                                         color_map: [[0, [0.9, 0.6, 0.3]], [1, [0.1, 0.2, 0.7]]]}}]
    - [0, {type: povray_layer, pigment: {type: checker, size: 0.25, color1: [1, 1, 1],
                                         color2: [0.2, 0.8, 0.3]},
           filter: 0.3, transmit: 0.4}]
    - [0, {type: povray_layer, pigment: {type: radial, frequency: 5,
                                         color_map: [[0, [1, 0.2, 0.2]], [1, [0.2, 0.2, 1]]]},
           transmit: 0.6}]
materials:
  floor: {type: povray, pigment: [0.8, 0.75, 0.7], diffuse: 0.7}
  mirror: {type: povray, pigment: [0.05, 0.05, 0.05], diffuse: 0.1, reflection: 0.9}
shapes:
  - {type: plane, material: floor}
  - {type: sphere, center: [0, 1, 0], radius: 1, material: mirror}
lights:
  - {type: point, position: [-3, 5, -4], intensity: 1}
