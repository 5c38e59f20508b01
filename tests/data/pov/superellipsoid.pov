// Superellipsoids (solid_superellipsoid.cpp): the sphere e = n = 1, a rounded box, a rounded
// cylinder (e = 1) turned to show that its axis is z, flat and pinched exponents (n = 2, e = 3),
// a non-uniform scale, and one cut from a box.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 6, -9> look_at <0, 0.6, 0> angle 60 }
light_source { <-5, 10, -6> rgb 1 }
light_source { <6, 5, -3> rgb 0.4 }
plane { y, -0.01 pigment { checker rgb 0.8, rgb 0.5 scale 1.5 } }
#declare F = finish { phong 0.6 specular 0.2 }
superellipsoid { <1, 1> translate <-4, 1, 1.5> pigment { rgb <0.9, 0.3, 0.2> } finish { F } }
superellipsoid { <0.2, 0.2> rotate <0, 30, 0> translate <-1.5, 1, 1.5> pigment { rgb <0.2, 0.6, 0.9> } finish { F } }
superellipsoid { <1, 0.25> rotate <-60, 20, 0> translate <1.2, 1, 1.5> pigment { rgb <0.3, 0.8, 0.4> } finish { F } }
superellipsoid { <0.5, 2> rotate <20, 40, 0> translate <4, 1, 1.5> pigment { rgb <0.9, 0.8, 0.3> } finish { F } }
superellipsoid { <3, 0.5> rotate <-30, 20, 10> translate <-3, 1, -1.8> pigment { rgb <0.8, 0.4, 0.9> } finish { F } }
superellipsoid { <0.6, 0.1> scale <1.2, 0.5, 0.8> rotate y*-25 translate <0, 0.5, -1.5> pigment { rgb <0.9, 0.6, 0.5> } finish { F } }
difference {
  box { <-0.9, 0, -0.9>, <0.9, 1.6, 0.9> }
  superellipsoid { <0.4, 0.4> scale 1.1 translate <0.6, 1.3, -0.6> }
  translate <3, 0, -1.8> pigment { rgb <0.5, 0.9, 0.9> } finish { F }
}
