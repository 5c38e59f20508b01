# Bad: a sphere centre coordinate of 1e300 (outside +-1e15).
glint: 1
shapes:
  - type: sphere
    center: [1e300, 0, 0]
