// POV-Ray's turn of a text by 0.001° about x, y and z (glint/io/pov_text_turn.h): the bottom
// edge of a row of underscores, 9 em along it, seen through an orthographic window 2e-4 em
// high. Turned, that edge climbs 9·π/180000 = 1.57e-4 em there: the top fifth of the window is
// glyph, the rest background (POV-Ray and glint); without the turn all of it would be glyph.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <9, -0.2429, -5> direction z right 0.0002*x up 0.0002*y }
light_source { <0, 0, -100> rgb 1 }
background { rgb 0.1 }
text { ttf "cyrvetic.ttf" "____________________", 0.1, 0
  pigment { rgb 1 } finish { ambient 1 diffuse 0 } }
