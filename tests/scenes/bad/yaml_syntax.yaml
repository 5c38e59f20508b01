# Bad: YAML syntax error (unclosed flow sequence).
glint: 1
shapes:
  - {type: sphere, center: [0, 0, 0, radius: 1}
