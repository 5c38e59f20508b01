// An image_map wrapped round a cylinder by a cylindrical warp instead of map_type 2 (reference
// §3.4.7.5.5.7: "these warps use the same mapping as the image maps use"), turned after the warp.
#version 3.7;
global_settings { assumed_gamma 1 ambient_light 1 }
camera { location <0, 1, -5> look_at <0, 1, 0> angle 50 }
light_source { <-4, 9, -8> rgb 0.9 }
background { rgb <0.2, 0.25, 0.3> }
#default { finish { ambient 0.25 diffuse 0.7 } }
cylinder { <0, 0, 0>, <0, 2, 0>, 1
  pigment { image_map { png "test.png" interpolate 2 } scale <0.5/pi, 2, 1> warp { cylindrical orientation y dist_exp 1 } rotate 30*y }
}
