// Block patterns of textures (checker, hexagon, brick with texture entries), read as the same
// pattern over the entries' pigments when the entries share their finish (pov_texture_list.cpp).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -7> look_at <0, 0.6, 0> angle 60 }
light_source { <-4, 8, -6> rgb 1 }
#declare Shiny = finish { ambient 0.1 diffuse 0.7 phong 0.8 phong_size 30 }
#declare Red = texture { pigment { rgb <0.9, 0.2, 0.1> } finish { Shiny } }
#declare Pale = texture { pigment { rgb <0.9, 0.9, 0.8> } finish { Shiny } }
#declare Striped = texture { pigment { gradient x color_map { [0 rgb 0.1] [1 rgb <0.2, 0.5, 0.9>] } scale 0.3 } finish { Shiny } }
plane { y, 0 texture { checker texture { Red } texture { Pale } scale 0.8 rotate y*20 } }
sphere { <-1.8, 1, 0>, 1 texture { checker texture { Striped }, texture { Pale } scale 0.5 translate 0.1 } }
box { <-0.6, 0, -0.6>, <0.6, 1.6, 0.6> rotate y*30
  texture { hexagon texture { Red } texture { Pale } texture { Striped } scale 0.25 rotate x*90 } }
sphere { <1.9, 1, 0.3>, 1 texture { brick texture { Pale } texture { Red } brick_size <0.5, 0.2, 0.3> mortar 0.05 } }
