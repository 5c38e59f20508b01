// text objects glint reads from POV-Ray SDL, rendered by both renderers in
// tests/unit/pov_reader_test.cpp (PovRender.TextMatchesPovRay): timrom with kerning ("AV"), a
// counter ('o', 'e'), a vector offset, cyrvetic rotated and scaled, and a difference of a box and
// a text cut through it.
#version 3.7;
#include "colors.inc"
global_settings { assumed_gamma 1.0 }
camera { location <0.2, 2.2, -5.5> look_at <0, 0.9, 0> angle 55 right x * image_width / image_height }
light_source { <4, 8, -6> color White }
light_source { <-5, 4, -3> color rgb 0.4 }
#default { finish { ambient 0.1 diffuse 0.7 } }
plane { y, 0 pigment { color rgb <0.8, 0.8, 0.7> } }
text { ttf "timrom.ttf" "AVote" 0.3, 0 pigment { Red } finish { phong 0.5 } translate <-2.6, 1.4, 0> }
text { ttf "cyrvetic.ttf" "Glint" 0.5, <0.05, 0.03, 0> pigment { Blue } scale <1.2, 1, 1> rotate y * -25 translate <0.3, 1.3, -0.4> }
difference {
  box { <-0.1, -0.1, 0.05>, <2.05, 0.8, 0.4> }
  text { ttf "timrom.ttf" "Hole" 0.5, 0 translate <0.05, 0.05, 0> }
  pigment { rgb <0.9, 0.7, 0.2> }
  rotate x * -20 translate <-2.2, 0.05, -0.8>
}
text { ttf "crystal.ttf" "Sa" 0.2, 0 pigment { Green } rotate x * 90 scale 0.8 translate <0.8, 0.17, -1.8> }
background { color rgb <0.1, 0.12, 0.2> }
