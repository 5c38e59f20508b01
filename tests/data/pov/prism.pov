// Prisms with linear_spline and linear_sweep (pov_prism.cpp): the manual's frame (two nested
// sub-prisms, the inner one a hole), the last sub-prism closed automatically, a concave outline
// under rotate and non-uniform scale, one in a difference, and a reflective one.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 7, -9> look_at <0, 0.5, 0> angle 55 }
light_source { <-5, 10, -6> rgb 1 }
light_source { <6, 5, -3> rgb 0.4 }
plane { y, 0 pigment { checker rgb 0.8, rgb 0.5 scale 1.5 } }
prism { linear_spline 0, 1, 10, <0,0>, <6,0>, <6,8>, <0,8>, <0,0>, <1,1>, <5,1>, <5,7>, <1,7>, <1,1>
  scale 0.35 translate <-4.5, 0, -0.5> pigment { rgb <0.9, 0.3, 0.2> } finish { phong 0.6 } }
prism { 0.2, 1.4, 6, <-1,-1>, <1,-1>, <1.2,0.2>, <0,-0.2>, <-1.2,0.2>, <-1,1>
  rotate y*25 scale <1, 1.3, 0.8> translate <0, 0, 0.5> pigment { rgb <0.2, 0.6, 0.9> } }
difference {
  box { <-0.8, 0, -0.8>, <0.8, 1.2, 0.8> }
  prism { -0.1, 1.3, 4, <-0.4,-0.4>, <0.4,-0.4>, <0,0.5>, <-0.4,-0.4> rotate x*0 }
  translate <3, 0, -1> pigment { rgb <0.9, 0.8, 0.3> }
}
prism { 0, 2, 3, <0,0>, <1,0>, <0.5,1> translate <2.5, 0, 2> pigment { rgb <0.5, 0.9, 0.5> } finish { reflection 0.3 } }
