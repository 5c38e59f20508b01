# QA: filter and transmit that vary over a surface (filter_transmit: a checker of the pigment's own pattern whose colours differ in them, exported as `checker rgb <...> filter 0 transmit 0.6, rgb <...> filter 0.5 transmit 0`) on a sphere and a box, over a checker floor.
glint: 1
image: {resolution: [160, 120]}
camera: {position: [0, 1.5, 6], look_at: [0, 0.8, 0], fov: 45}
background: [0.6, 0.7, 0.9]
integrator: {ambient: 1}
materials:
  ft:
    type: povray
    pigment: {type: checker, color1: [0.9, 0.3, 0.2], color2: [0.2, 0.3, 0.9], transform: [{scale: 0.5}]}
    filter_transmit: {type: checker, color1: [0, 0.6, 0], color2: [0.5, 0, 0], transform: [{scale: 0.5}]}
  floor: {type: povray, pigment: {type: checker, color1: 0.9, color2: 0.2}}
shapes:
  - {type: plane, material: floor}
  - {type: sphere, center: [-1.2, 1, 0], radius: 1, material: ft}
  - {type: box, corner1: [0.4, 0.1, -0.6], corner2: [2, 1.7, 0.6], material: ft}
lights: [{type: point, position: [-3, 5, 4], intensity: 1}]
