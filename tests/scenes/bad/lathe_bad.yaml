# Bad: lathes, every problem reported.
glint: 1
shapes:
  - {type: lathe, spline: hermite, points: [[1, 0], [1, 1]]}
  - {type: lathe, spline: bezier, points: [[1, 0], [1, 1], [1, 2], [1, 3], [1, 4]]}
  - {type: lathe, spline: cubic, points: [[1, 0], [1, 1], [1, 2]]}
  - {type: lathe, points: [[1, 0], [1]]}
  - {type: lathe, points: [[1, 0], [2e15, 1]]}
  - {type: lathe}
