# Bad: misspelt key "fvo" inside camera (should be "fov").
glint: 1
camera:
  position: [0, 1, 5]
  fvo: 40
