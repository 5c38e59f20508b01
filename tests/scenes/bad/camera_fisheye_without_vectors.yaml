# Bad: a fisheye camera needs the camera vectors.
glint: 1
camera:
  type: fisheye
  position: [0, 1, 0]
  look_at: [0, 1, 1]
