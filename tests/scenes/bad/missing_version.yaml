# Bad: the "glint" format version is missing.
shapes:
  - {type: sphere, radius: 1}
