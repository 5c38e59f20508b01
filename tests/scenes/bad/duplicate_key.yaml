# Bad: the key "fov" is written twice in the camera map.
glint: 1
camera:
  fov: 40
  position: [0, 1, 5]
  fov: 50
