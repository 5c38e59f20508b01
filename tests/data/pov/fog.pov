// Ground fog over a floor, a matte and a mirror sphere (fog on reflected rays too), read as
// written by POV-Ray and glint (tests/unit/pov_reader_test.cpp PovRender).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.2, -6> look_at <0, 0.8, 0> angle 55 }
background { rgb <0.3, 0.45, 0.7> }
fog { fog_type 2 distance 10 color rgbt <0.85, 0.85, 0.8, 0.15> fog_offset 0.4 fog_alt 0.6 }
light_source { <-4, 8, -5> color rgb 1 }
plane { y, 0 pigment { rgb <0.6, 0.55, 0.5> } }
sphere { <-1.3, 1, 1>, 1 pigment { rgb <0.2, 0.5, 0.8> } finish { phong 0.5 } }
sphere { <1.4, 0.9, 0>, 0.9 pigment { rgb 0.05 } finish { reflection 0.85 diffuse 0.1 } }
