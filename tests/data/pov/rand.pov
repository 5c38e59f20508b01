// POV-Ray's seed()/rand() (glint: pov_expr.cpp): every #debug line must be what POV-Ray 3.7
// prints. Seeds of every kind (negative, fractional, beyond 32 bits, not finite is left out:
// POV-Ray cannot write one), and two streams drawn in turn (each keeps its own state).
#version 3.7;
#macro Show(V) #local S = seed(V); #debug concat(str(V, 0, 3), ": ", str(rand(S), 0, 16), " ", str(rand(S), 0, 16), "\n") #end
Show(0) Show(1) Show(-1) Show(2.7) Show(-2.7) Show(3) Show(12345) Show(1234567)
Show(2147483647) Show(2147483648) Show(-2147483648) Show(-2147483649) Show(4294967297) Show(1e10)
#declare A = seed(42);
#declare B = seed(43);
#declare I = 0;
#while (I < 10)
  #debug concat(str(rand(A), 0, 16), " ", str(rand(B), 0, 16), "\n")
  #declare I = I + 1;
#end
// A use as the sample scenes make of it: a position drawn from the stream.
#declare P = <rand(A), rand(A), rand(A)> * 10 - 5;
#debug concat(vstr(3, P, ", ", 0, 12), "\n")
camera { location -z look_at 0 }
