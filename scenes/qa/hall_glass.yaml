# QA (hall, report only): the physical hall material exported to its closest POV-Ray finish; differences are explained in docs/povray-compat.md.
glint: 1
image: {resolution: [160, 120]}
camera: {position: [0, 1.5, 5], look_at: [0, 0.8, 0], fov: 40}
background: [0.5, 0.6, 0.8]
integrator: {ambient: 0.1, max_depth: 6}
materials:
  glass: {type: hall, preset: glass, ior: 1.5}
  plastic: {type: hall, preset: plastic, color: [0.8, 0.3, 0.1]}
  floor: {type: hall, color: {type: checker, size: 0.5, color1: 0.8, color2: 0.2}}
shapes:
  - {type: plane, material: floor}
  - {type: sphere, center: [-1.1, 1, 0], radius: 0.9, material: glass}
  - {type: sphere, center: [1.1, 0.8, 0], radius: 0.8, material: plastic}
lights: [{type: point, position: [3, 5, 4], intensity: 1}]
