# Bad: sphere radius given as a string.
glint: 1
shapes:
  - type: sphere
    radius: "big"
