# Bad: prisms, every problem reported.
glint: 1
shapes:
  - {type: prism, heights: [1, 1], contours: [[[0, 0], [1, 0], [0, 1]]]}
  - {type: prism, heights: [0, 1], contours: [[[0, 0], [1, 0]]]}
  - {type: prism, heights: [0], contours: [[[0, 0], [1, 0], [0, 1]]]}
  - {type: prism, contours: [[[0, 0], [1, 0], [0, 1]]]}
  - {type: prism, heights: [0, 1], contours: [[[0, 0], [1, 0, 2], [0, 1]]]}
  - {type: prism, heights: [0, 1], contours: [[[0, 0], [1, 1], [2, 2]]]}
  - {type: prism, heights: [0, 1], contours: [[[0, 0], [2e15, 0], [0, 1]]]}
  - {type: prism, heights: [0, 1]}
