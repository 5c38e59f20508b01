// Image maps (plugins/texture/image.cpp projections; pov_image_map.cpp): POV-Ray's own
// test.png on a plane (once, partly outside, so the checker behind shows through), a sphere
// (map_type 1, bilinear), an open cylinder (map_type 2, once) and a torus (map_type 5,
// normalized distance); plasma3.png (a palette with transparent entries: alpha as transmit)
// with transmit all; plasma2.png with gamma 2.2, filter all and bicubic.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -12> look_at <0, 1.2, 0> angle 60 }
light_source { <-6, 12, -9> rgb 1 }
light_source { <6, 5, -6> rgb 0.5 }
background { rgb <0.2, 0.3, 0.5> }
plane { y, -1 pigment { checker rgb 0.8, rgb 0.3 } }
plane { z, 3 pigment { checker rgb <0.9, 0.5, 0.2>, rgb <0.2, 0.5, 0.9> scale 0.7 } }
plane { z, 0 clipped_by { box { <-0.4, -0.3, -1>, <1.3, 1.2, 1> } }
  pigment { image_map { png "test.png" once } } scale 2.4 translate <-6, -0.3, 1> }
sphere { 0, 1.2 pigment { image_map { png "test.png" map_type 1 interpolate 2 } }
  rotate <20, -70, 0> translate <-1, 0.4, 0> }
cylinder { <0, 0, 0>, <0, 1, 0>, 1 open
  pigment { image_map { png "test.png" map_type 2 once interpolate 2 } }
  translate <0, -0.2, 0> scale <0.9, 3, 0.9> rotate <0, 50, 0> translate <2, -0.4, 0> }
torus { 1, 0.4 pigment { image_map { png "test.png" map_type 5 interpolate 4 } }
  rotate <-50, 30, 0> translate <4.6, 1.2, 0> }
plane { z, 0 clipped_by { box { <0.02, 0.02, -1>, <0.98, 0.98, 1> } }
  pigment { image_map { png "plasma3.png" transmit all 0.2 interpolate 2 } }
  scale 2.2 rotate <0, 15, 0> translate <-4.2, 2.3, 0> }
plane { z, 0 clipped_by { box { <0.02, 0.02, -1>, <0.98, 0.98, 1> } }
  pigment { image_map { png "plasma2.png" gamma 2.2 filter all 0.6 interpolate 3 } }
  scale 2 rotate <0, -20, 0> translate <1.8, 2.6, 0> }
