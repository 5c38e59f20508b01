// Language semantics: every #debug line below is compared with POV-Ray 3.7's own output
// (tests/unit/pov_reader_test.cpp, PovLanguage.DebugOutputMatchesPovRay).
#version 3.7;
#declare G = 1;
#macro SetLocal(V)
  #local G = V;          // a new G local to the macro
  #debug concat("in macro local G=", str(G, 0, 0), "\n")
#end
#macro SetDeclare(V)
  #declare G = V;        // the existing global G
#end
SetLocal(5)
#debug concat("after local G=", str(G, 0, 0), "\n")
SetDeclare(7)
#debug concat("after declare G=", str(G, 0, 0), "\n")
#macro Outer()
  #local L = 10;
  Inner()
  #debug concat("outer sees L=", str(L, 0, 0), "\n")
#end
#macro Inner()
  #declare L = L + 1;    // most local existing L: Outer's
#end
Outer()
#ifdef (L) #debug "L leaked\n" #else #debug "L gone\n" #end
#macro Fact(N) #if (N <= 1) 1 #else N * Fact(N - 1) #end #end
#debug concat("fact(6)=", str(Fact(6), 0, 0), "\n")
#declare S = 0;
#for (I, 1, 10, 3) #declare S = S + I; #end
#debug concat("for sum=", str(S, 0, 0), " I=", str(I, 0, 0), "\n")
#declare N = 0; #declare K = 0;
#while (N < 5) #declare K = K + N * N; #declare N = N + 1; #end
#debug concat("while K=", str(K, 0, 0), "\n")
#declare W = "";
#for (J, 0, 4)
  #switch (J)
    #case (0) #declare W = concat(W, "a"); #break
    #case (1) #case (2) #declare W = concat(W, "b"); #break
    #range (3, 3.5) #declare W = concat(W, "c"); #break
    #else #declare W = concat(W, "d");
  #end
#end
#debug concat("switch ", W, "\n")
#declare A = array[2][3] { {1, 2, 3}, {4, 5, 6} }
#declare A[1][2] = 60;
#debug concat("array ", str(A[0][1] + A[1][2], 0, 0), " dims ", str(dimensions(A), 0, 0),
              " size ", str(dimension_size(A, 2), 0, 0), "\n")
#declare V = <1, 2, 3> * 2 + 1;
#debug concat("vector ", vstr(3, V, ",", 0, 1), "\n")
#declare C = rgb <0.2, 0.4, 0.6> * 0.5;
#debug concat("color ", vstr(5, C, ",", 0, 2), "\n")
#declare C2 = color red 1 green 0.5 filter 0.25;
#debug concat("color2 ", vstr(5, C2, ",", 0, 2), "\n")
#declare D = vcross(x, y) + vrotate(x, <0, 90, 0>);
#debug concat("cross+rotate ", vstr(3, D, ",", 0, 3), "\n")
#debug concat("vlength ", str(vlength(<3, 4, 12>), 0, 3), " vnormalize.y ",
              str(vnormalize(<0, 3, 4>).y, 0, 3), " dot ", str(vdot(<1, 2, 3>, <4, 5, 6>), 0, 0), "\n")
#debug concat("mod ", str(mod(-7, 3), 0, 0), " int ", str(int(-2.7), 0, 0), " div ",
              str(div(7, 2), 0, 0), " floor ", str(floor(-2.5), 0, 0), "\n")
#debug concat("select ", str(select(-1, 10, 20), 0, 0), str(select(0, 10, 20, 30), 0, 0),
              str(select(2, 10, 20, 30), 0, 0), " min ", str(min(3, 1, 2), 0, 0), " max ",
              str(max(3, 1, 2), 0, 0), "\n")
#debug concat("pow ", str(pow(2, 10), 0, 0), " sqrt ", str(sqrt(2), 0, 6), " pi ",
              str(pi, 0, 6), " radians ", str(radians(180), 0, 6), "\n")
#debug concat("cmp ", str((1 < 2) + (2 <= 2) + (3 = 3) + (1 != 1) + (2 > 3), 0, 0), " logic ",
              str((1 & 0) + (1 | 0) + !0, 0, 0), " ternary ", str((2 > 1 ? 5 : 6), 0, 0), "\n")
#debug concat("strings ", substr("glint", 2, 3), " ", str(strlen("abc"), 0, 0), " ",
              chr(65), " ", strupr("ab"), " ", str(val("12.5"), 0, 1), " ", str(asc("A"), 0, 0), "\n")
#debug concat("str ", str(3.14159, 8, 2), "|", str(-3.5, -8, 1), "|", str(42, 0, -1), "\n")
#debug concat("dot ", str(V.x, 0, 0), str(V.y, 0, 0), str(C.red, 0, 1), str(C2.filter, 0, 2), "\n")
#debug concat("promote ", vstr(3, 2 * <1, 1, 1> - 1, ",", 0, 0), "\n")
#declare B = true;
#if (B & version >= 3.7) #debug "version ok\n" #end
#ifndef (Undefined_Thing) #debug "ifndef ok\n" #end
#if (0) #debug "no\n" #elseif (1) #debug "elseif ok\n" #else #debug "no\n" #end
#declare U = 3; #undef U
#ifdef (U) #debug "undef failed\n" #else #debug "undef ok\n" #end
#declare T1 = rgbt 1; #declare F5 = rgbft 0.5; #declare R1 = rgb 0.25;
#debug concat("rgbt 1 ", vstr(5, T1, ",", 0, 2), " rgbft ", vstr(5, F5, ",", 0, 2), "\n")
#debug concat("rgb 0.25 ", vstr(5, R1, ",", 0, 2), "\n")
#macro Double_It(P) #declare P = P * 2; #end
#declare Q = 21; Double_It(Q) Double_It(Q + 0)
#debug concat("by reference ", str(Q, 0, 0), "\n")
// #ifdef and defined() of one array element (reference §3.3.2.6.2; portfolio/html_gen.inc)
#declare Sparse = array[3][2];
#declare Sparse[1][1] = 5;
#ifdef (Sparse[0][1]) #debug "ifdef Sparse[0][1]: set\n" #else #debug "ifdef Sparse[0][1]: unset\n" #end
#ifndef (Sparse[1][1]) #debug "ifndef Sparse[1][1]: unset\n" #else #debug "ifndef Sparse[1][1]: set\n" #end
#debug concat("defined(Sparse[2][0]) = ", str(defined(Sparse[2][0]), 0, 0), ", defined(Sparse[1][1]) = ", str(defined(Sparse[1][1]), 0, 0), "\n")
