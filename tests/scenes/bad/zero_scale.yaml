# Bad: zero scale factor in a transform.
glint: 1
shapes:
  - type: sphere
    transform:
      - {scale: [1, 0, 1]}
