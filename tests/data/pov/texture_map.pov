// glint test scene: POV-Ray's texture_map (reference manual "Texture Maps"), whose entries are
// whole textures shaded on their own and blended by the pattern's value: matte against shiny
// and reflecting, a ripples normal in one entry, glass against an opaque paint (refraction and
// shadows blended), declared textures as entries, modifiers and transforms on the pattern; a
// checker and a hexagon of textures that differ in finish and normal.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 3, -9> look_at <0, 0.8, 0> angle 50 }
light_source { <-6, 9, -7> rgb 1 }
light_source { <5, 4, -6> rgb 0.4 }
sky_sphere { pigment { gradient y color_map { [0 rgb <0.3, 0.4, 0.8>] [1 rgb <0.9, 0.8, 0.5>] } } }
// A checker of textures that differ in finish (a texture_map over the checker's cells).
plane { y, 0
  texture {
    checker
      texture { pigment { rgb 0.85 } finish { diffuse 0.7 } }
      texture { pigment { rgb <0.25, 0.3, 0.35> } finish { diffuse 0.5 reflection 0.25 phong 0.6 } }
    scale 1.5 rotate y * 20
  }
}

// A hexagon of three textures, one with a normal.
sphere { <-3.2, 0.5, -2.2>, 0.5
  texture {
    hexagon
      texture { pigment { rgb <0.9, 0.9, 0.2> } finish { phong 1 } }
      texture { pigment { rgb <0.2, 0.7, 0.9> } normal { gradient x 0.8 } }
      texture { pigment { rgb <0.9, 0.3, 0.6> } finish { ambient 0.4 diffuse 0.4 } }
    scale 0.15 rotate x * 70
  }
}

#declare T_Matte = texture { pigment { rgb <0.9, 0.2, 0.1> } finish { ambient 0.15 diffuse 0.7 } }
#declare T_Shiny = texture {
  pigment { rgb <0.1, 0.6, 0.3> }
  finish { ambient 0.05 diffuse 0.4 phong 0.9 phong_size 60 reflection 0.4 }
}

// Matte to shiny along x, the map turned and scaled with the texture.
sphere { <-2.4, 1, 0>, 1
  texture {
    gradient x
    texture_map { [0.2 T_Matte] [0.8 T_Shiny] }
    scale 0.7 rotate z * 30
  }
}

// Onion rings with a sine wave; one entry carries a ripples normal.
sphere { <0, 1, 1>, 1
  texture {
    onion sine_wave frequency 1.5
    texture_map {
      [0 pigment { rgb <0.9, 0.85, 0.3> } finish { specular 0.6 roughness 0.02 }]
      [1 pigment { rgb <0.2, 0.3, 0.9> } normal { ripples 0.6 scale 0.3 } finish { diffuse 0.8 }]
    }
    scale 0.5
  }
}

// Glass and paint in radial sectors: refraction, its shadows and their blend.
sphere { <2.4, 1, 0>, 1
  texture {
    radial frequency 4 triangle_wave
    texture_map {
      [0.3 pigment { rgb <0.9, 0.9, 1> filter 0.85 } finish { ambient 0 diffuse 0.1 phong 1 reflection 0.1 }]
      [0.7 pigment { rgb <0.8, 0.4, 0.1> } finish { diffuse 0.7 }]
    }
    rotate x * 90
  }
  interior { ior 1.45 }
}

// A box whose texture_map jumps: two entries at one value, a third beyond.
box { <-1, 0, -3>, <1, 0.6, -2>
  texture {
    gradient z
    texture_map {
      [0.5 pigment { rgb <0.2, 0.8, 0.8> } finish { phong 0.5 }]
      [0.5 pigment { rgb <0.8, 0.2, 0.8> } finish { ambient 0.3 }]
      [1 pigment { rgb 1 } finish { reflection 0.3 diffuse 0.3 }]
    }
    scale 0.8
  }
}
