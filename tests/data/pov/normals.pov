// Normal perturbation read from SDL (reference manual §3.4.6.2): ripples and waves (POV-Ray's 10
// centres, measured) with amounts, bump_size, frequency and phase, a declared normal scaled again,
// normals on rotated, non-uniformly scaled and translated objects (they follow the object), and
// one written straight on an object. Lit by a point light with phong highlights; no reflection.
// Rendered by glint and POV-Ray alike.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -7> look_at <0, 0.6, 0> angle 50 }
light_source { <3, 8, -4> color rgb 1 }
background { rgb <0.1, 0.1, 0.15> }
#declare Ripple = normal { ripples 0.6 scale 0.7 }
plane { y, 0
  texture { pigment { rgb <0.3, 0.5, 0.8> } normal { Ripple scale 1.5 } finish { phong 0.5 phong_size 20 } }
}
sphere { <-2, 1, 0>, 1
  texture { pigment { rgb <0.9, 0.6, 0.3> } normal { waves 0.8 frequency 2 phase 0.2 scale 0.4 }
            finish { phong 0.6 } }
}
sphere { <0, 1, 0>, 1
  pigment { rgb <0.7, 0.7, 0.7> }
  normal { ripples bump_size 1.2 scale 0.3 rotate z * 30 }
  finish { phong 0.4 }
}
box { <-0.6, -0.6, -0.6>, <0.6, 0.6, 0.6>
  texture { pigment { rgb <0.4, 0.8, 0.4> } normal { waves 1 frequency 3 phase 0.1 scale 0.5 } }
  rotate y * 25 scale <1, 1.3, 1> translate <2, 0.78, 0>
}
sphere { <0, 0, 0>, 0.6
  texture { pigment { rgb <0.8, 0.3, 0.5> } normal { ripples 1 scale 0.15 } finish { phong 0.5 } }
  scale <1.4, 1, 1> translate <-1, 0.6, -2>
}
sphere { <1.2, 0.5, -2.2>, 0.5
  texture { pigment { rgb <0.6, 0.5, 0.3> } normal { waves -0.5 scale 0.1 } }
}
