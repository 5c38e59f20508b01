# Bad: the panoramic camera spans 180° each way whatever the angle; it has none.
glint: 1
camera:
  type: panoramic
  angle: 120
  direction: [0, 0, 1]
