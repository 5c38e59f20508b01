// CSG read from SDL: intersection, difference, merge, inverse, clipped_by, a union inside an
// intersection (a real node, its inner surfaces kept) and texture inheritance (a texture on the
// CSG applies to the children that have none). Rendered by glint and POV-Ray alike.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 10 adc_bailout 0 }
camera { location <0, 2.2, -6> look_at <0, 0.7, 0> angle 45 }
light_source { <4, 6, -5> color rgb 1 }
background { rgb <0.1, 0.1, 0.15> }
#declare Red = texture { pigment { rgb <0.8, 0.2, 0.15> } finish { phong 0.4 } }
plane { y, 0 pigment { rgb 0.6 } }
intersection {
  sphere { <-0.5, 0, 0>, 1 }
  sphere { <0.5, 0, 0>, 1 pigment { rgb <0.2, 0.3, 0.8> } }
  texture { Red }
  rotate <0, -30, 0> translate <-2, 1, 0>
}
difference {
  sphere { 0, 0.9 }
  sphere { <0.4, 0.4, -0.6>, 0.55 pigment { rgb <0.2, 0.7, 0.3> } }
  pigment { rgb <0.8, 0.8, 0.75> }
  translate <0, 1, 0>
}
intersection {
  union {
    sphere { <-0.3, 0, 0>, 0.5 }
    sphere { <0.3, 0, 0>, 0.5 pigment { rgb <0.9, 0.7, 0.2> } }
  }
  plane { z, -0.1 inverse }
  pigment { rgb <0.2, 0.7, 0.3> }
  translate <2, 0.8, 0>
}
merge {
  sphere { <-0.25, 0, 0>, 0.35 }
  sphere { <0.25, 0, 0>, 0.35 }
  pigment { rgb <0.8, 0.5, 0.6> }
  translate <-1, 0.35, -1.5>
}
sphere { 0, 0.45
  pigment { rgb <0.7, 0.7, 0.2> }
  clipped_by { plane { y, 0.15 } }
  rotate <30, 0, 0> translate <1, 0.4, -1.5>
}
