// POV-Ray's polygon (reference §3.4.5.2.5) on glint's SDL path: the manual's letters P and O
// (an outline with a hole), a V without one, the manual's unclosed square, sub-polygons nested
// three deep (an island in a hole: two outlines, one mesh) beside a separate square, and a
// polygon of 3-D points turned out of the xy plane.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 6, -30> look_at <0, 3.2, 0> angle 42 }
light_source { <20, 50, -100> rgb 1 }
background { rgb <0.5, 0.7, 0.9> }
#declare P = polygon { 12,
  <0, 0>, <0, 6>, <4, 6>, <4, 3>, <1, 3>, <1, 0>, <0, 0>,
  <1, 4>, <1, 5>, <3, 5>, <3, 4>, <1, 4> }
#declare O = polygon { 10,
  <0, 0>, <0, 6>, <4, 6>, <4, 0>, <0, 0>,
  <1, 1>, <1, 5>, <3, 5>, <3, 1>, <1, 1> }
#declare V = polygon { 8, <1, 0>, <0, 6>, <1, 6>, <2, 1>, <3, 6>, <4, 6>, <3, 0>, <1, 0> }
union {
  object { P translate -10*x }
  object { O translate -5*x }
  object { V }
  pigment { rgb <1, 0, 0.3> }
  finish { ambient 0.1 diffuse 0.6 }
}
polygon { 4, <0, 0>, <0, 1>, <1, 1>, <1, 0> scale 3 translate <5.5, 0, 0>
  pigment { checker rgb 1 rgb <0.2, 0.2, 0.6> scale 0.5 } }
polygon { 25,
  <0, 0>, <5, 0>, <5, 5>, <0, 5>, <0, 0>,
  <1, 1>, <4, 1>, <4, 4>, <1, 4>, <1, 1>,
  <2, 2>, <3, 2>, <3, 3>, <2, 3>, <2, 2>,
  <2.3, 2.3>, <2.7, 2.3>, <2.7, 2.7>, <2.3, 2.7>, <2.3, 2.3>,
  <6, 0>, <7, 0>, <7, 1>, <6, 1>, <6, 0>
  pigment { rgb <0.2, 0.8, 0.3> } translate <-7, 7, 0> }
polygon { 5, <0, 0, 0>, <2, 0, 1>, <3, 2, 1.5>, <1, 3, 0.5>, <0, 0, 0>
  pigment { rgb <0.9, 0.7, 0.2> } rotate <-20, 30, 0> translate <4, 6.5, 0> }
plane { y, 0 pigment { rgb <0.3, 1, 0> } }
