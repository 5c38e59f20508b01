# Bad: misspelt top-level key "camra" (should be "camera").
glint: 1
camra:
  fov: 40
