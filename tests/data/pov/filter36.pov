// Filter under #version 3.6 rules (the povray material's legacy_filter): the local terms'
// opacity is 1 − t − f·max(r, g, b) of the pigment, not 3.7's 1 − f − t. Filtering spheres and
// a pane of several colours, filter and transmit, lit and in ambient light, over a checker.
#version 3.6;
global_settings { assumed_gamma 1.0 max_trace_level 6 }
camera { location <0, 2, -9> look_at <0, 0.8, 0> angle 55 }
light_source { <-5, 9, -7> rgb 1 }
background { rgb <0.2, 0.5, 0.8> }
plane { y, -1 pigment { checker rgb 0.9, rgb 0.2 } }
plane { z, 4 pigment { checker rgb <0.9, 0.6, 0.2>, rgb <0.1, 0.3, 0.6> scale 0.8 } }
sphere { <-2.6, 0.4, 0>, 1 pigment { rgbf <0.8, 0.4, 0.3, 0.5> } finish { phong 0.6 } }
sphere { <0, 0.4, 0>, 1 pigment { rgbft <0.2, 0.9, 0.4, 0.7, 0.1> } finish { ambient 0.4 diffuse 0.5 } }
sphere { <2.6, 0.4, 0>, 1 pigment { rgbf <1, 1, 1, 0.9> } interior { ior 1.3 } }
box { <-1.5, 1.6, -1>, <1.5, 2.6, -0.98>
  pigment { rgbf <0.5, 0.3, 0.9, 0.6> } finish { ambient 1 diffuse 0 } }
