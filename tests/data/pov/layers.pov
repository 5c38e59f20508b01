// Layered textures (reference manual "Layered Textures"): a reflective, highlighted sphere under
// a transmitting checker layer, a filtering glass-like sphere under a transmitting green layer,
// their shadows on a floor under a layer whose transmit varies along a gradient. Read by glint
// (tests/unit/layers_test.cpp) and POV-Ray 3.7.
#version 3.7;
global_settings { assumed_gamma 1.0 ambient_light rgb 1 max_trace_level 5 }
camera { location <0, 2.5, -6> look_at <0, 0.8, 0> angle 45 }
light_source { <3, 8, -4> color rgb 1 }
background { rgb <0.1, 0.15, 0.3> }
plane { y, 0 texture { pigment { rgb <0.8, 0.75, 0.7> } finish { ambient 0.1 diffuse 0.7 } }
  // transmit varying along the pattern (the material's filter_transmit)
  texture { pigment { gradient x color_map { [0 rgbt <1, 1, 1, 1>] [1 rgbt <0.2, 0.5, 0.2, 0.3>] }
                      triangle_wave scale 1.5 } finish { diffuse 0.5 } } }
#declare Striped = texture { pigment { rgb <0.2, 0.3, 0.8> } finish { reflection 0.25 specular 0.5 } }
texture { pigment { checker rgbt <1, 0.2, 0.1, 0.6>, rgbt <1, 1, 1, 0.6> scale 0.4 }
          finish { ambient 0.2 diffuse 0.5 phong 0.8 phong_size 30 reflection 0.1 } }
sphere { <-1.2, 1, 0>, 1 texture { Striped } }
sphere { <1.2, 1, 0>, 1
  texture { pigment { rgbf <1, 0.9, 0.6, 0.7> } finish { diffuse 0.3 } }
  texture { pigment { rgbt <0, 1, 0.3, 0.5> } finish { ambient 0.05 diffuse 0.4 specular 0.6 } } }
