# Bad: a spherical camera's vertical angle of 0.
glint: 1
camera:
  type: spherical
  angle: 360
  vertical_angle: 0
  direction: [0, 0, 1]
