# Bad: an instance inside a definition (instances cannot be nested).
glint: 1
definitions:
  pebble: {type: sphere, radius: 0.25}
  pile:
    type: group
    shapes:
      - {type: sphere, radius: 0.5}
      - {type: instance, of: pebble}
