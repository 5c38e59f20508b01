# Bad: warps (docs/scene-format.md "Warps"), every problem reported.
glint: 1
materials:
  a: {type: povray, pigment: {type: checker, warps: {type: repeat}}}
  b: {type: povray, pigment: {type: checker, warps: [{type: repeat, direction: [1, 1, 0]}, {type: spiral}]}}
  c: {type: povray, pigment: {type: onion, warps: [{type: black_hole, center: [0.2, 0.5, 0], radius: 0.4, repeat: [1, 1, 0]}]}}
  d: {type: povray, pigment: {type: onion, warps: [{type: black_hole, center: [0, 0, 0]}, {type: spherical, orientation: [0, 0, 0]}]}}
  e: {type: povray, pigment: {type: onion, warps: [{type: cubic, dist_exp: 1}, 7, {type: transform}]}}
  f: {type: povray, normal: {type: marble, warps: [{type: cubic}]}}
shapes:
  - {type: sphere, material: a}
