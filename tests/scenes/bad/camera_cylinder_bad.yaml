# Bad: a cylinder camera's type out of 1-4, its angle over a whole turn, a perspective key.
glint: 1
camera:
  type: cylinder
  cylinder: 5
  angle: 400
  fov: 30
  direction: [0, 0, 1]
