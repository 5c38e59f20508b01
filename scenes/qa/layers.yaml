# QA: layered textures: a reflective base under a transmitting checker layer with phong, a filtering sphere under a transmitting green layer, shadows.
glint: 1
image: {resolution: [160, 120]}
camera: {position: [0, 2.5, -6], look_at: [0, 0.8, 0], fov: 45}
background: [0.1, 0.15, 0.3]
integrator: {ambient: 1}
materials:
  floor: {type: povray, pigment: [0.8, 0.75, 0.7], diffuse: 0.7}
  striped:
    type: povray
    pigment: [0.2, 0.3, 0.8]
    reflection: 0.25
    specular: 0.5
    layers:
      - [0, {type: povray_layer, pigment: {type: checker, size: 0.4, color1: [1, 0.2, 0.1],
                                          color2: 1},
             transmit: 0.6, ambient: 0.2, diffuse: 0.5, phong: 0.8, phong_size: 30,
             reflection: 0.1}]
  tinted:
    type: povray
    pigment: [1, 0.9, 0.6]
    filter: 0.7
    diffuse: 0.3
    layers:
      - [0, {type: povray_layer, pigment: [0, 1, 0.3], transmit: 0.5, ambient: 0.05,
             diffuse: 0.4, specular: 0.6}]
shapes:
  - {type: plane, material: floor}
  - {type: sphere, center: [-1.2, 1, 0], radius: 1, material: striped}
  - {type: sphere, center: [1.2, 1, 0], radius: 1, material: tinted}
lights: [{type: point, position: [3, 8, -4], intensity: 1}]
