# Bad: a fisheye's angle over a whole turn and a vertical angle it has no use for.
glint: 1
camera:
  type: fisheye
  angle: 400
  vertical_angle: 30
  direction: [0, 0, 1]
