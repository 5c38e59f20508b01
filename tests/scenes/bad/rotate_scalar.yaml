# Bad: rotate given a single number.
glint: 1
shapes:
  - type: sphere
    transform: [{rotate: 45}]
