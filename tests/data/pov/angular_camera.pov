// POV-Ray's angular cameras (glint/render/camera_angular.h) on one scene: a checker floor, a
// gradient sky and a ring of spheres at known azimuths and heights around the camera. The
// vectors' lengths are not 1 (up 1.5, right 2, direction 3) so that their measured roles (the
// fisheye's circle, the ultra_wide_angle's vertical angle, the panoramic ellipsoid) are
// exercised. Camera_type (1 fisheye, 2 ultra_wide_angle, 3 panoramic, 4 spherical) is declared
// by the file that includes this one (pov_reader_test.cpp).
#version 3.7;
global_settings { assumed_gamma 1.0 }
#ifndef (Camera_type) #declare Camera_type = 1; #end
camera {
  #switch (Camera_type)
    #case (1) fisheye angle 200 #break
    #case (2) ultra_wide_angle angle 160 #break
    #case (3) panoramic #break
    #case (4) spherical angle 240, 130 #break
  #end
  location <0, 1.2, 0>
  direction 3*z right 2*x up 1.5*y
  look_at <0.5, 1.2, 4>
}
light_source { <-6, 10, -4> rgb 1 }
sky_sphere { pigment { gradient y color_map { [0 rgb <0.9, 0.9, 0.8>] [1 rgb <0.2, 0.4, 0.9>] } } }
plane { y, 0 pigment { checker rgb 0.85, rgb 0.35 scale 0.7 } }
#declare I = 0;
#while (I < 9)
  #declare Az = -80 + 20*I;
  sphere { <0, 0.4 + 0.3*mod(I, 3), 3.5>, 0.35 rotate y*Az
    pigment { rgb <0.5 + 0.5*sin(I), 0.5 + 0.5*cos(I*1.7), 0.5 + 0.5*sin(I*2.3)> }
    finish { phong 0.5 } }
  #declare I = I + 1;
#end
box { <-0.5, 0, -0.5>, <0.5, 2.5, 0.5> rotate y*30 translate <-2, 0, -3>
  pigment { rgb <0.8, 0.5, 0.2> } }
