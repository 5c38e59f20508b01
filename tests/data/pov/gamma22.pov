// assumed_gamma 2.2: POV-Ray computes on the numbers as written and writes v^2.2 to its linear
// files; glint reads it as image.working_space {gamma: 2.2} (tests/unit/pov_reader_test.cpp).
#version 3.7;
global_settings { assumed_gamma 2.2 }
camera { location <0, 1, -4> look_at <0, 0.5, 0> }
light_source { <3, 5, -4> color rgb 1.2 }
sphere { <0, 0.6, 0>, 0.6 pigment { color rgb <0.8, 0.4, 0.2> } finish { phong 0.5 } }
plane { y, 0 pigment { checker color rgb 0.9, color rgb 0.2 } }
background { color rgb <0.2, 0.3, 0.5> }
