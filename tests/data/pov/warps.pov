// POV-Ray's warps (reference §3.4.7.5.5) on glint's SDL path: repeat with offset and flip,
// black holes (one repeated), the mapping warps of the manual's own examples (spherical,
// cylindrical, toroidal hexagons), planar, cubic, and transforms between warps.
#version 3.7;
global_settings { assumed_gamma 1 ambient_light 1 }
camera { location <0, 3, -9> look_at <0, 0.6, 0> angle 50 }
light_source { <-4, 9, -8> rgb 0.9 }
background { rgb <0.2, 0.25, 0.3> }
#default { finish { ambient 0.25 diffuse 0.7 } }

// The floor: a checker repeated along x, each copy shifted and every other one mirrored.
plane { y, 0
  pigment { checker rgb <0.9, 0.8, 0.6> rgb <0.3, 0.2, 0.1> scale 0.4
    warp { repeat 1.5*x offset <0, 0, 0.27> flip <0, 0, 1> } rotate 15*y }
}
// The back wall: onion rings pulled by a repeated black hole, and one pushed.
plane { z, 4
  pigment { onion color_map { [0 rgb <0.1, 0.3, 0.6>] [0.5 rgb <0.9, 0.9, 1>] [1 rgb <0.1, 0.3, 0.6>] }
    scale 0.35
    warp { black_hole <0.6, 0.6, 0>, 0.5 strength 1.5 repeat <1.2, 1.2, 0> }
    warp { black_hole <-2.5, 3, 0>, 1.2 falloff 1 inverse }
  }
}
// The manual's three mapping-warp examples (§3.4.7.5.5.7).
sphere { <-2.6, 1, 0>, 1
  pigment { hexagon rgb <1, 0.3, 0.2> rgb <1, 0.9, 0.3> rgb <0.2, 0.4, 1>
    scale <0.5/pi, 0.25/pi, 1>*0.1 warp { spherical orientation y dist_exp 1 } }
}
cylinder { <0, 0, 0>, <0, 2, 0>, 0.8
  pigment { hexagon rgb <1, 0.3, 0.2> rgb <1, 0.9, 0.3> rgb <0.2, 0.4, 1>
    scale <0.5/pi, 1, 1>*0.1 warp { cylindrical orientation y dist_exp 1 } }
}
torus { 1, 0.35 rotate -60*x translate <2.6, 1.2, 0>
  pigment { hexagon rgb <1, 0.3, 0.2> rgb <1, 0.9, 0.3> rgb <0.2, 0.4, 1>
    scale 0.1 warp { toroidal orientation y dist_exp 1 major_radius 1 } }
}
// A cube wrapped by the cubic warp; a ball whose colours come from the plane y = 0.5.
box { -0.5, 0.5 rotate <20, 35, 0> translate <-1.1, 0.5, -2.2>
  pigment { gradient x color_map { [0 rgb <0.9, 0.2, 0.2>] [1 rgb <0.2, 0.9, 0.2>] }
    frequency 4 warp { cubic } }
}
sphere { <1.2, 0.55, -2.3>, 0.55
  pigment { checker rgb <0.95, 0.95, 0.95> rgb <0.1, 0.5, 0.3> scale 0.2
    warp { planar y, 0.5 } rotate 30*y }
}
// Transforms before, between and after warps, in a pigment_map: the inner pigments follow the
// transforms, not the warps.
sphere { <0, 2.6, 1.5>, 0.5
  pigment { gradient y pigment_map { [0 checker rgb 1 rgb 0 scale 0.1] [1 rgb <0.8, 0.3, 0.9>] }
    scale 0.5 warp { repeat 0.4*y flip y } rotate 30*z warp { planar <1, 1, 0>, 0.2 } translate 0.1*x }
}
