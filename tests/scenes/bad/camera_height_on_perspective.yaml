# Bad: height is an orthographic key.
glint: 1
camera:
  type: perspective
  height: 3
