# Bad: camera fov of 180 degrees (must be strictly between 0 and 180).
glint: 1
camera:
  type: perspective
  fov: 180
