# QA: agate without its built-in turbulence (agate_turb 0: measured closed form), through colour maps, on turned spheres and a floor.
glint: 1
image: {resolution: [160, 120]}
camera: {position: [0, 2.2, -6], look_at: [0, 0.9, 0], fov: 50}
background: [0.1, 0.15, 0.3]
integrator: {ambient: 1}
materials:
  floor:
    type: povray
    pigment: {type: agate, agate_turb: 0, transform: [{scale: 0.7}],
              color_map: [[0, [0.9, 0.85, 0.8]], [1, [0.3, 0.2, 0.1]]]}
    diffuse: 0.7
  left:
    type: povray
    pigment: {type: agate, agate_turb: 0, transform: [{scale: 0.3}, {rotate: [60, 20, 0]}],
              color_map: [[0, [1, 1, 1]], [0.5, [0.95, 0.75, 0.5]], [0.5, [0.9, 0.7, 0.5]],
                          [0.6, [0.9, 0.7, 0.4]], [0.6, [1, 0.7, 0.4]], [1, [0.6, 0.3, 0]]]}
    phong: 0.5
  right:
    type: povray
    pigment: {type: agate, agate_turb: 0, wave: triangle, frequency: 2,
              transform: [{scale: 0.5}, {rotate: [0, 30, 45]}],
              color_map: [[0, [0.1, 0.3, 0.6]], [1, [0.8, 0.9, 1]]]}
    phong: 0.5
shapes:
  - {type: plane, material: floor}
  - {type: sphere, center: [-1.2, 1, 0], radius: 1, material: left}
  - {type: sphere, center: [1.2, 1, 0], radius: 1, material: right}
lights:
  - {type: point, position: [-4, 8, -6], intensity: 1}
