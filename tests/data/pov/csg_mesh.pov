// Closed meshes inside CSG (reference manual 3.4.2.2.3 "Mesh": a mesh with an inside_vector is
// a solid): a turned cube mesh minus a sphere, a sphere cut by an octahedron mesh, a glass
// merge of an octahedron mesh and a sphere, and a difference of two meshes scaled unevenly.
#version 3.7;
global_settings { assumed_gamma 1 max_trace_level 9 }
camera { location <0, 2.4, -7> look_at <0, 0.8, 0> angle 48 }
light_source { <3, 8, -6> rgb 1 }
background { rgb <0.4, 0.5, 0.7> }
plane { y, 0 pigment { checker rgb 0.9, rgb 0.15 scale 0.5 } }

#macro Cube(S)
mesh {
  triangle { <-S,-S,-S>, <-S, S,-S>, < S, S,-S> } triangle { <-S,-S,-S>, < S, S,-S>, < S,-S,-S> }
  triangle { <-S,-S, S>, < S, S, S>, <-S, S, S> } triangle { <-S,-S, S>, < S,-S, S>, < S, S, S> }
  triangle { <-S,-S,-S>, <-S,-S, S>, <-S, S, S> } triangle { <-S,-S,-S>, <-S, S, S>, <-S, S,-S> }
  triangle { < S,-S,-S>, < S, S, S>, < S,-S, S> } triangle { < S,-S,-S>, < S, S,-S>, < S, S, S> }
  triangle { <-S,-S,-S>, < S,-S, S>, <-S,-S, S> } triangle { <-S,-S,-S>, < S,-S,-S>, < S,-S, S> }
  triangle { <-S, S,-S>, <-S, S, S>, < S, S, S> } triangle { <-S, S,-S>, < S, S, S>, < S, S,-S> }
  inside_vector <0.3, 0.5, 1>
}
#end

#macro Octahedron(R)
mesh {
  triangle { <R,0,0>, <0,R,0>, <0,0,R> } triangle { <0,R,0>, <-R,0,0>, <0,0,R> }
  triangle { <-R,0,0>, <0,-R,0>, <0,0,R> } triangle { <0,-R,0>, <R,0,0>, <0,0,R> }
  triangle { <0,R,0>, <R,0,0>, <0,0,-R> } triangle { <-R,0,0>, <0,R,0>, <0,0,-R> }
  triangle { <0,-R,0>, <-R,0,0>, <0,0,-R> } triangle { <R,0,0>, <0,-R,0>, <0,0,-R> }
  inside_vector y
}
#end

difference {
  object { Cube(0.8) }
  sphere { <0.3, 0.3, -0.8>, 0.75 pigment { rgb <0.2, 0.8, 0.3> } }
  pigment { rgb <0.9, 0.2, 0.1> } finish { phong 0.4 }
  rotate <20, -35, 0> translate <-2.3, 1.1, 0>
}
intersection {
  sphere { 0, 0.8 pigment { rgb <0.9, 0.8, 0.2> } }
  object { Octahedron(1.1) pigment { rgb <0.2, 0.5, 0.9> } }
  rotate <0, 25, 0> translate <0, 1.0, 0.6>
}
merge {
  object { Octahedron(0.9) }
  sphere { <0, 0.55, 0>, 0.5 }
  pigment { rgbt <1, 1, 1, 0.9> } finish { ambient 0 diffuse 0 } interior { ior 1.5 }
  translate <2.1, 1.0, -0.3>
}
difference {
  object { Cube(1) }
  object { Cube(1) scale <0.6, 0.6, 2> rotate z*45 }
  pigment { rgb <0.8, 0.5, 0.9> }
  scale <0.5, 0.35, 0.4> rotate y*-20 translate <0.2, 0.35, -2.2>
}
