// Thin symmetric biconvex airfoil (3 % thick, parabolic arcs y = +-2 tau x (1 - x), chord 1,
// leading edge at the origin) in a small supersonic domain; one layer of prisms in z (symmetry
// planes), so the flow is two-dimensional. -setnumber ha <airfoil size> -setnumber hf <far size>
// -setnumber tau <thickness ratio> (default 0.03)
If (!Exists(ha))
  ha = 0.01;
EndIf
If (!Exists(hf))
  hf = 0.06;
EndIf
SetFactory("Built-in");
If (!Exists(tau))
  tau = 0.03;
EndIf
N = Round(1 / ha);
Point(1) = {0, 0, 0, ha};
Point(2) = {1, 0, 0, ha};
For k In {1 : N - 1}
  x = k / N;
  Point(1000 + k) = {x, 2 * tau * x * (1 - x), 0, ha};
  Point(3000 + k) = {x, -2 * tau * x * (1 - x), 0, ha};
EndFor
up[] = {1};
For k In {1 : N - 1}
  up[] += {1000 + k};
EndFor
up[] += {2};
lo[] = {2};
For k In {N - 1 : 1 : -1}
  lo[] += {3000 + k};
EndFor
lo[] += {1};
Spline(1) = up[];
Spline(2) = lo[];
Point(11) = {-0.3, -0.8, 0, hf};
Point(12) = {1.3, -0.8, 0, hf};
Point(13) = {1.3, 0.8, 0, hf};
Point(14) = {-0.3, 0.8, 0, hf};
Line(11) = {11, 12};
Line(12) = {12, 13};
Line(13) = {13, 14};
Line(14) = {14, 11};
Curve Loop(1) = {11, 12, 13, 14};
Curve Loop(2) = {1, 2};
Plane Surface(1) = {1, 2};
v[] = Extrude {0, 0, 0.02} { Surface{1}; Layers{1}; Recombine; };
Physical Surface("symmetry") = {1, v[0]};
Physical Surface("farfield") = {v[2], v[4]};
Physical Surface("outflow") = {v[3]};
Physical Surface("inflow") = {v[5]};
Physical Surface("wall") = {v[6], v[7]};
Physical Volume("fluid") = {v[1]};
