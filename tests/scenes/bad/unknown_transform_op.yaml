# Bad: unknown transform operation "shear".
glint: 1
shapes:
  - type: sphere
    transform:
      - {translate: [0, 1, 0]}
      - {shear: [1, 0, 0]}
