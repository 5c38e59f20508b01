// The analytic solids glint reads from POV-Ray SDL, rendered by both renderers in
// tests/unit/pov_reader_test.cpp (PovRender.SolidsMatchPovRay).
#version 3.7;
#include "colors.inc"
global_settings { assumed_gamma 1.0 }
camera { location <0.5, 3, -6> look_at <0, 0.6, 0> angle 60 right x * image_width / image_height }
light_source { <5, 8, -4> color White }
light_source { <-4, 6, -2> color rgb 0.4 }
#default { finish { ambient 0.1 diffuse 0.7 } }
plane { y, 0 pigment { color rgb <0.8, 0.8, 0.7> } }
box { <-3, 0, 1>, <-2, 1, 2> pigment { Red } finish { phong 0.5 } rotate y * 20 }
cylinder { <-1.5, 0, 0>, <-1.5, 1.5, 0>, 0.4 pigment { Green } }
cylinder { <-0.5, 0.4, -1>, <0.3, 1.2, -0.2>, 0.3 open pigment { Orange } }
cone { <1, 0, 0>, 0.6, <1, 1.4, 0>, 0.2 pigment { Blue } finish { specular 0.5 } }
cone { <2.2, 0, 0.6>, 0.5, <2.2, 1.6, 0.6>, 0 pigment { Yellow } }
cone { 0, 0.4, y, 0.1 open pigment { Cyan } scale <1, 0.6, 1> rotate z * 70 translate <0.3, 0.5, -2> }
disc { <-1, 1.3, -1.8>, <0.2, 1, -0.3>, 0.6, 0.25 pigment { Magenta } }
torus { 0.6, 0.15 sturm pigment { rgb <0.9, 0.6, 0.2> } rotate x * 70 translate <1.8, 0.8, -1.5> }
union {
  box { -0.3, 0.3 }
  torus { 0.5, 0.08 }
  pigment { color rgb <0.6, 0.4, 0.9> }
  matrix <1, 0, 0, 0.3, 1, 0, 0, 0, 1, 0, 0, 0> rotate y * 30 translate <-0.2, 0.3, 1.8>
}
background { color rgb <0.1, 0.12, 0.2> }
