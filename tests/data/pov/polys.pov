// The polynomial solids glint reads from POV-Ray SDL (quadric, cubic, quartic, poly, polynomial,
// shapes.inc's quadrics), rendered by both renderers in
// tests/unit/pov_reader_test.cpp (PovRender.PolysMatchPovRay).
#version 3.7;
#include "colors.inc"
#include "shapes.inc"
global_settings { assumed_gamma 1.0 }
camera { location <0.5, 3, -6> look_at <0, 0.6, 0> angle 60 right x * image_width / image_height }
light_source { <5, 8, -4> color White }
light_source { <-4, 6, -2> color rgb 0.4 }
#default { finish { ambient 0.1 diffuse 0.7 } }
plane { y, 0 pigment { color rgb <0.8, 0.8, 0.7> } }
// shapes.inc's infinite cylinder cut by a box, and its paraboloid clipped by one.
intersection { object { Cylinder_Y scale 0.4 } box { <-1, 0, -1>, <1, 1.2, 1> }
               pigment { Green } translate <-2, 0, 0.5> }
object { Paraboloid_Y scale <0.5, 1, 0.5> pigment { Orange } finish { phong 0.5 }
         clipped_by { box { <-1, 0, -1>, <1, 1, 1> } } translate <-0.6, 0.01, 1.2> }
// An ellipsoid quadric, an hourglass (QCone_Y-like hyperboloid) clipped by a sphere.
quadric { <1, 4, 2>, <0.5, 0, 0>, <0, 0, 0>, -0.4 pigment { Red } translate <1.8, 0.4, 0.8> }
quadric { <1, -0.8, 1>, <0, 0, 0>, <0, 0, 0>, -0.05 clipped_by { sphere { 0, 0.7 } }
          pigment { Blue } translate <0.6, 0.8, -0.2> }
// The manual's torus as a quartic (major √40, minor √12) and in the polynomial syntax.
quartic { < 1,   0,   0,   0,   2,   0,   0,   2,   0, -104,   0,   0,   0,   0,   0,   0,
            0,   0,   0,   0,   1,   0,   0,   2,   0,  56,   0,   0,   0,   0,   1,   0,
         -104,   0, 784 > sturm pigment { Yellow } scale 0.08 rotate x * 60 translate <-1, 0.6, -1.6> }
polynomial { 4, xyz(4,0,0):1, xyz(2,2,0):2, xyz(2,0,2):2, xyz(2,0,0):-104, xyz(0,4,0):1,
             xyz(0,2,2):2, xyz(0,2,0):56, xyz(0,0,4):1, xyz(0,0,2):-104, xyz(0,0,0):784
             pigment { Cyan } scale 0.06 translate <1.9, 0.21, -1.4> }
// A cubic: the monkey saddle y = x³ − 3xz² inside a sphere, as poly and as cubic.
intersection { poly { 3, <1, 0, 0, 0, 0, 0, 0, -3, 0, 0, 0, 0, 0, 0, 0, -1, 0, 0, 0, 0> }
               sphere { 0, 0.5 } pigment { Magenta } translate <0.2, 0.7, -2.2> }
