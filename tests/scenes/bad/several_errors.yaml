# Bad: several independent errors in one file; every one must be reported.
glint: 1
image:
  resolution: [640, 480]
  spp: 0
camera:
  fov: abc
shapes:
  - {type: sphere, radius: -1, colour: red}
  - {type: teapot}
  - {type: plane, normal: [0, 0, 0]}
