# Bad: camera look_at equals its position.
glint: 1
camera:
  position: [1, 2, 3]
  look_at: [1, 2, 3]
