# Bad: an empty material name.
glint: 1
shapes:
  - {type: sphere, material: ""}
