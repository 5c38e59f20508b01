# Bad: a translation beyond the coordinate limit.
glint: 1
shapes:
  - type: sphere
    transform: [{translate: [1e300, 0, 0]}]
