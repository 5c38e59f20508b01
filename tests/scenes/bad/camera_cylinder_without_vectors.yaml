# Bad: a cylinder camera needs the camera vectors.
glint: 1
camera:
  type: cylinder
  position: [0, 1, 0]
  look_at: [0, 1, 1]
