# Bad: a sphere centre coordinate written as .nan.
glint: 1
shapes:
  - type: sphere
    center: [0, .nan, 0]
