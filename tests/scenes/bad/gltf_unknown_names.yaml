# Bad: overrides and a camera naming what the glTF file does not have.
glint: 1
camera: {gltf: Back}
shapes:
  - type: gltf
    file: ../../data/gltf/lamp_quad.gltf
    materials: {Glossy: {type: hall}}
    lights: {Sun: false}
