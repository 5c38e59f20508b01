# Bad: include cycle; this file includes cycle_b.yaml, which includes this file.
glint: 1
include: cycle_b.yaml
