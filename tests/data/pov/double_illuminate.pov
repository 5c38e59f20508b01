// double_illuminate (the povray material's double_illuminate): two filtering panes and a disc
// lit from behind, one of each pair with the modifier (diffuse with |N·L| through the surface,
// the Blinn highlight where N·H > 0), and a union passing it to its parts.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -10> look_at <0, 1, 0> angle 50 }
light_source { <-3, 6, 12> rgb 1.2 }
light_source { <8, 10, -10> rgb 0.3 }
plane { y, -1 pigment { rgb <0.3, 0.5, 0.7> } }
box { <-4, -0.5, 0>, <-1.2, 2.5, 0.1> pigment { rgbf <1, 1, 1, 0.7> } double_illuminate }
box { <1.2, -0.5, 0>, <4, 2.5, 0.1> pigment { rgbf <1, 1, 1, 0.7> } }
disc { <-0.5, 3.6, 0>, z, 0.8 pigment { rgb <0.8, 0.6, 0.4> } finish { specular 0.6 roughness 0.05 } double_illuminate }
union {
  disc { <0.9, 3.6, 0>, z, 0.5 }
  disc { <2.2, 3.6, 0>, z, 0.5 }
  pigment { rgb <0.4, 0.8, 0.5> } double_illuminate
}
sphere { <0, 0.2, 1.5>, 0.7 pigment { rgb <0.9, 0.3, 0.2> } }
