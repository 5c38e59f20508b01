# Bad: cylinder and angle belong to the cylinder camera.
glint: 1
camera:
  direction: [0, 0, 1]
  angle: 90
  cylinder: 2
