// sky_sphere and shadowless (fill) lights, read as written by POV-Ray and glint
// (tests/unit/pov_reader_test.cpp PovRender). The sky is a scaled checker seen
// directly and in a mirror; a shadowless light lights the floor inside the sphere's shadow and
// adds no highlight to the phong sphere.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -5> look_at <0, 0.8, 0> angle 60 }
sky_sphere {
  pigment { checker rgb <0.2, 0.35, 0.8>, rgb <0.9, 0.85, 0.7> scale 0.4 }
}
light_source { <-3, 6, -4> color rgb 0.8 }
light_source { <4, 3, -2> color rgb <0.3, 0.3, 0.25> shadowless }
plane { y, 0 pigment { rgb <0.7, 0.7, 0.65> } }
sphere { <0, 1, 0>, 1 pigment { rgb <0.8, 0.3, 0.2> } finish { phong 0.8 phong_size 40 } }
sphere { <2.2, 0.7, 1.5>, 0.7 pigment { rgb 0.05 } finish { reflection 0.9 ambient 0 diffuse 0.1 } }
