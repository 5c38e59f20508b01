// No #version and no assumed_gamma: POV-Ray 3.7 parses with the 3.62 rules and writes
// sRGB-decoded values to its linear files; glint reads it as image.working_space srgb.
camera { location <0, 1, -4> look_at <0, 0.5, 0> }
light_source { <3, 5, -4> color rgb 1 }
sphere { <0, 0.6, 0>, 0.6 pigment { color rgb <0.8, 0.4, 0.2> } finish { specular 0.4 } }
plane { y, 0 pigment { checker color rgb 0.9, color rgb 0.2 } }
background { color rgb <0.2, 0.3, 0.5> }
