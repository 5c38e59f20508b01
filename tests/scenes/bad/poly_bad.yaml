glint: 1
camera: {position: [0, 0, 5], look_at: [0, 0, 0]}
shapes:
  - {type: quadric, coefficients: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0]}
  - {type: quadric, coefficients: [0, 0, 0, 0, 0, 0, 0, 0, 0, 2]}
  - {type: quadric, coefficients: [1, 1, 1]}
  - {type: quadric, coefficients: [1, 1, 1, 0, 0, 0, 0, 0, .nan, -1]}
  - {type: poly, order: 5, coefficients: [1]}
  - {type: poly, coefficients: [1, 0, 0, 0, 0, 0, 0, 0, 0, -1]}
  - {type: poly, order: 3, coefficients: [1, 0, 0, 0, 0, 0, 0, 0, 0, -1]}
  - {type: quadric}
