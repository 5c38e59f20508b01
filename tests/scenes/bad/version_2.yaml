# Bad: unsupported format version "glint: 2".
glint: 2
shapes:
  - {type: sphere, radius: 1}
