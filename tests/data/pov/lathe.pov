// Lathes (solid_lathe.cpp): one of each spline (the manual's thick tube in linear_spline, a
// quadratic vase, a cubic goblet, a Bezier bulb), a glass one (closed, refracting), one cut
// from a box, a non-uniform scale, and a camera at the height of the tube's rim so rays graze
// it nearly level.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 8 }
camera { location <0, 2.5, -11> look_at <0, 1.6, 0> angle 62 }
light_source { <-6, 12, -8> rgb 1 }
light_source { <7, 6, -4> rgb 0.4 }
plane { y, -0.01 pigment { checker rgb 0.8, rgb 0.5 scale 1.5 } }
#declare F = finish { phong 0.6 specular 0.2 }
lathe { linear_spline 5, <0.6, 0>, <1, 0>, <1, 2.5>, <0.6, 2.5>, <0.6, 0>
  translate <-4.5, 0, 1.5> pigment { rgb <0.9, 0.3, 0.2> } finish { F } }
lathe { quadratic_spline 6, <0, -1>, <0, 0>, <1.1, 0.4>, <0.5, 1.8>, <0.9, 2.8>, <1.2, 3.5>
  translate <-1.5, 0, 1.5> pigment { rgb <0.2, 0.6, 0.9> } finish { F } }
lathe { cubic_spline 8, <0, -0.5>, <0, 0>, <0.9, 0.1>, <0.15, 0.6>, <0.15, 1.6>, <1, 2.4>,
  <0.9, 3>, <0.5, 3.2>
  translate <1.5, 0, 1.5> pigment { rgb <0.3, 0.8, 0.4> } finish { F } }
lathe { bezier_spline 8, <0, 0>, <1.5, 0>, <1.5, 1.4>, <0.4, 1.6>, <0.4, 1.6>, <0.2, 1.8>,
  <0.6, 2.4>, <0, 2.6>
  translate <4.5, 0, 1.5> pigment { rgb <0.9, 0.8, 0.3> } finish { F } }
lathe { linear_spline 4, <0, 0>, <1, 0.8>, <0.4, 2>, <0, 2.2>
  translate <-2.8, 0, -2> pigment { rgbf <0.9, 0.95, 1, 0.9> } finish { phong 0.8 reflection 0.1 }
  interior { ior 1.5 } }
difference {
  box { <-0.9, 0, -0.9>, <0.9, 1.6, 0.9> }
  lathe { cubic_spline 6, <0, -0.5>, <0, 0>, <1, 0.5>, <0.8, 1.4>, <0, 1.8>, <0, 2> translate <0.5, 0.6, -0.5> }
  translate <0.6, 0, -2.2> pigment { rgb <0.5, 0.9, 0.9> } finish { F }
}
lathe { bezier_spline 4, <0.2, 0>, <1.6, 0.3>, <1.2, 1.2>, <0.2, 1.4>
  scale <1.4, 0.8, 0.6> rotate <0, 35, 20> translate <3.6, 0.4, -2.2> pigment { rgb <0.8, 0.4, 0.9> } finish { F } }
