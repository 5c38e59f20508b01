# Bad: a glTF file inside a definition, and a gltf shape without a file.
glint: 1
definitions:
  thing: {type: gltf, file: ../../data/gltf/lamp_quad.gltf}
shapes:
  - {type: gltf}
