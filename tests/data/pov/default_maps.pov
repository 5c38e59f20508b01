// Patterns written without a color_map take POV-Ray's built-in maps (wood, marble, radial) or
// black to white (onion), read as written by POV-Ray and glint (tests/unit/default_map_test.cpp).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.2, -6> look_at <0, 0.9, 0> angle 50 }
light_source { <-4, 8, -6> color rgb 1 }
background { rgb <0.1, 0.15, 0.3> }
plane { y, 0 pigment { onion scale 1.3 } finish { diffuse 0.7 ambient 0.1 } }
sphere { <-2.1, 1, 0>, 0.95 pigment { wood scale 0.23 rotate <70, 20, 0> } finish { phong 0.5 } }
sphere { <0, 1, 0>, 0.95 pigment { marble scale 0.41 rotate 35*z } finish { phong 0.5 } }
sphere { <2.1, 1, 0>, 0.95 pigment { radial frequency 3 rotate <30, 0, 20> } finish { phong 0.5 } }
