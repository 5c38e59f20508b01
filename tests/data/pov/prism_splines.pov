// Prisms of curves (pov_prism.cpp, the glyph solid's cubic segments): the manual's quadratic
// and cubic frames (a control point before each sub-prism, the cubic one another after), a
// Bezier rounded square with a Bezier hole, a cubic one under rotate and non-uniform scale, and
// a quadratic one cut from a box.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 7, -9> look_at <0, 0.5, 0> angle 55 }
light_source { <-5, 10, -6> rgb 1 }
light_source { <6, 5, -3> rgb 0.4 }
plane { y, 0 pigment { checker rgb 0.8, rgb 0.5 scale 1.5 } }
prism { quadratic_spline 0, 1, 12,
  <1,-1>, <0,0>, <6,0>, <6,8>, <0,8>, <0,0>,
  <2,0>, <1,1>, <5,1>, <5,7>, <1,7>, <1,1>
  scale 0.35 translate <-4.8, 0, -0.5> pigment { rgb <0.9, 0.3, 0.2> } finish { phong 0.6 } }
prism { cubic_spline 0, 1, 14,
  <1,-1>, <0,0>, <6,0>, <6,8>, <0,8>, <0,0>, <-1,1>,
  <2,0>, <1,1>, <5,1>, <5,7>, <1,7>, <1,1>, <0,2>
  scale 0.3 translate <-1.6, 0, -0.5> pigment { rgb <0.2, 0.6, 0.9> } finish { phong 0.6 } }
prism { bezier_spline 0, 1.2, 32,
  <-1,-1>, <-0.3,-1.4>, <0.3,-1.4>, <1,-1>,   <1,-1>, <1.4,-0.3>, <1.4,0.3>, <1,1>,
  <1,1>, <0.3,1.4>, <-0.3,1.4>, <-1,1>,       <-1,1>, <-1.4,0.3>, <-1.4,-0.3>, <-1,-1>,
  <-0.4,0>, <-0.4,0.5>, <0.4,0.5>, <0.4,0>,   <0.4,0>, <0.4,-0.5>, <-0.4,-0.5>, <-0.4,0>,
  <-0.2,-0.1>, <-0.1,-0.1>, <0.1,-0.1>, <0.2,-0.1>, <0.2,-0.1>, <0.1,0.1>, <-0.1,0.1>, <-0.2,-0.1>
  translate <1.8, 0, 0.3> pigment { rgb <0.3, 0.8, 0.4> } finish { phong 0.6 } }
prism { cubic_spline 0.2, 1.4, 7, <0,-1>, <1,0>, <0,1.2>, <-1.3,0>, <0,-1>, <1,0>, <0,1.2>
  rotate y*25 scale <1, 1.3, 0.8> translate <4.4, 0, 0.8> pigment { rgb <0.9, 0.8, 0.3> } }
difference {
  box { <-0.8, 0, -0.8>, <0.8, 1.2, 0.8> }
  prism { quadratic_spline -0.1, 1.3, 6, <-0.4,0.4>, <-0.4,-0.4>, <0.4,-0.4>, <0.3,0.5>, <-0.4,0.4>, <-0.4,-0.4>
    rotate y*20 }
  translate <0.5, 0, -2.6> pigment { rgb <0.8, 0.4, 0.9> }
}
// conic_sweep: the outline scaled by the height, from a cap at 0.3 and from the apex (height 0).
prism { conic_sweep linear_spline 0.3, 1.2, 5, <-1,-1>, <1,-1>, <1,1>, <-1,1>, <-1,-1>
  translate <-3.2, 0, -2.6> pigment { rgb <0.9, 0.5, 0.2> } }
prism { conic_sweep quadratic_spline 0, 1, 6, <-1,1>, <-1,-1>, <1,-1>, <1,1>, <-1,1>, <-1,-1>
  rotate x*180 translate <3.4, 1, -2.6> pigment { rgb <0.4, 0.5, 0.9> } finish { phong 0.5 } }
