# Bad: unknown shape type "cube".
glint: 1
shapes:
  - type: cube
    size: 1
