# Bad: includes a file that does not exist.
glint: 1
include: no_such_file.yaml
