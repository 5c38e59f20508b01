# Bad: image resolution with a non-integer width.
glint: 1
image:
  resolution: [640.5, 480]
