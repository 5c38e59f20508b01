// A scene of the features glint reads from POV-Ray SDL, rendered by both renderers in
// tests/unit/pov_reader_test.cpp (PovRender.MatchesPovRay).
#version 3.7;
#include "colors.inc"
global_settings { assumed_gamma 1.0 ambient_light rgb <0.8, 0.9, 1> max_trace_level 6 }
camera { location <0.5, 2, -5> look_at <0, 0.6, 0> angle 55 right x * image_width / image_height }
light_source { <5, 8, -4> color White }
light_source { <-4, 6, -2> color rgb 0.6 spotlight point_at <0, 0, 0> radius 20 falloff 35 tightness 2 }
light_source { <0, 10, 0> color rgb 0.3 parallel point_at <0.2, 0, 0.1> }
#default { finish { ambient 0.05 diffuse 0.7 } }
#declare R = 0.5;
#macro Ball(P, C, F)
  sphere { P, R pigment { color C } finish { F } }
#end
#for (I, 0, 2)
  Ball(<I - 1, R, 0>, <I / 2, 0.3, 1 - I / 2>, finish { phong 0.6 phong_size 30 })
#end
#declare Glass = material {
  texture { pigment { rgbf <0.95, 1, 0.95, 0.9> } finish { specular 0.5 roughness 0.02 reflection { 0.05, 0.8 fresnel on } conserve_energy } }
  interior { ior 1.5 fade_distance 1 fade_power 2 fade_color <0.6, 0.9, 0.7> }
}
sphere { <0.3, 0.45, -1.4>, 0.45 material { Glass } }
plane { y, 0 pigment { checker color White, color rgb <0.2, 0.25, 0.3> } finish { reflection 0.1 } }
union {
  box { <-0.4, 0, -0.4>, <0.4, 0.5, 0.4> }
  sphere { <0, 0.75, 0>, 0.25 pigment { Yellow } finish { specular 0.4 metallic } }
  pigment { color rgb <0.8, 0.3, 0.2> }
  scale <1, 1.2, 1> rotate y * 30 translate <1.6, 0, 1.2>
}
mesh {
  triangle { <-2.2, 0, 1>, <-1.2, 0, 1.5>, <-1.7, 1.2, 1.2> }
  triangle { <-2.2, 0, 1>, <-1.9, 0.2, 0>, <-1.7, 1.2, 1.2> }
  pigment { color rgb <0.3, 0.7, 0.4> }
}
background { color rgb <0.1, 0.12, 0.2> }
