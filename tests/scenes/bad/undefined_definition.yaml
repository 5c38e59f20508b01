# Bad: an instance of definition "rock", which is not defined.
glint: 1
definitions:
  pebble: {type: sphere, radius: 0.25}
shapes:
  - {type: instance, of: rock}
