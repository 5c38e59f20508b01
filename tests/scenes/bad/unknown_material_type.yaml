# Bad: unknown material type "metal" (the message lists the available types).
glint: 1
materials:
  shiny: {type: metal, color: 0.9}
