# Bad: a shape refers to material "blue", which is not defined.
glint: 1
materials:
  red: {type: hall, color: [0.8, 0.1, 0.1]}
shapes:
  - {type: sphere, radius: 1, material: blue}
