# Bad: negative sphere radius.
glint: 1
shapes:
  - type: sphere
    radius: -2
