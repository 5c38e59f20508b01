// no_shadow, no_image and no_reflection as POV-Ray and glint read them
// (tests/unit/pov_reader_test.cpp PovRender): a mirror shows a no_image sphere, which the
// camera does not see though it shadows the floor; a no_reflection box is seen but not in the
// mirror; a no_shadow cylinder casts no shadow; a union's no_shadow holds for its parts, and a
// transparent sheet in front of the mirror keeps reflected rays reflection rays.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 6 }
camera { location <0, 2, -6> look_at <0, 1, 0> angle 60 }
light_source { <-4, 8, -6> color rgb 1 }
plane { y, 0 pigment { checker rgb 0.8, rgb 0.3 } }
box { <-3, 0, 2.5>, <3, 3, 2.6> pigment { rgb 0.02 } finish { reflection 0.9 ambient 0 diffuse 0.1 } }
sphere { <-1.2, 0.8, -1>, 0.8 pigment { rgb <0.9, 0.2, 0.1> } no_image }
box { <0.4, 0, -0.8>, <1.4, 1.2, 0.2> pigment { rgb <0.2, 0.8, 0.3> } no_reflection }
cylinder { <2.2, 0, -1.5>, <2.2, 2, -1.5>, 0.3 pigment { rgb <0.2, 0.3, 0.9> } no_shadow }
union {
  sphere { <-0.3, 0.3, -2.5>, 0.3 }
  sphere { <0.5, 0.3, -2.8>, 0.3 }
  pigment { rgb 0.9 }
  no_shadow
}
box { <-3, 0, 1.5>, <3, 2.5, 1.55> pigment { rgbt <1, 1, 1, 0.7> } finish { ambient 0 diffuse 0.1 } }
