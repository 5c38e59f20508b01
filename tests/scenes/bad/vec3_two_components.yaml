# Bad: camera position has 2 components instead of 3.
glint: 1
camera:
  position: [0, 1]
