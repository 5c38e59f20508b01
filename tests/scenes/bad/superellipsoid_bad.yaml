# Bad: superellipsoid exponents, every problem reported.
glint: 1
shapes:
  - {type: superellipsoid, exponents: [0, 1]}
  - {type: superellipsoid, exponents: [1, 12]}
  - {type: superellipsoid, exponents: [1]}
  - {type: superellipsoid}
