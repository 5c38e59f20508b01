# Empty values: their errors point just after the key (they pointed at the next line, or
# past the end of the file).
camera:
  fov:
shapes:
  - radius:
    type: sphere
glint: 1
