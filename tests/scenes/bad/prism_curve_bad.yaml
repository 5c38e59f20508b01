# Bad: prisms of curves, every problem reported.
glint: 1
shapes:
  - {type: prism, spline: quadratic, heights: [0, 1], contours: [[[1, -1], [0, 0], [6, 0], [6, 8], [0, 8]]]}
  - {type: prism, spline: bezier, heights: [0, 1], contours: [[[0, 0], [1, 0], [1, 1], [0, 1], [0, 0]]]}
  - {type: prism, spline: cubic, heights: [0, 1], contours: [[[0, 0], [1, 0], [1, 1]]]}
  - {type: prism, spline: nurbs, heights: [0, 1], contours: [[[0, 0], [1, 0], [1, 1]]]}
  - {type: prism, sweep: conic, heights: [-1, 1], contours: [[[0, 0], [1, 0], [1, 1]]]}
  - {type: prism, sweep: radial, heights: [0, 1], contours: [[[0, 0], [1, 0], [1, 1]]]}
