// File I/O directives (reference §3.3.2.3): a seed for fuzz_pov (tools/dev fuzz), which starts
// from tests/data/pov. Writes in memory only, reads back, includes what it wrote.
#version 3.7;
global_settings { assumed_gamma 1 }
#fopen F "data.txt" write
#write (F, "\"name\",", 0.5, ",", <1, 2, 3>, ",", <1, 2>, ",\n", uint8 65, sint16le -2, "\n")
#fclose F
#fopen F "data.txt" append
#write (F, "-1e-3")
#fclose F
#fopen F "data.txt" read
#read (F, Name, Radius, Center)
#fclose F
#fopen F "part.inc" write
#write (F, "#declare Part = sphere { ", Center, ", ", Radius, " }\n")
#fclose F
#include "part.inc"
#declare Sparse = array[2];
#ifndef (Sparse[0]) #declare Sparse[0] = 1; #end
camera { location <0, 2, -8> look_at <1, 2, 3> }
light_source { <-5, 5, -5>, 1 }
object { Part pigment { rgb Sparse[0] } }
