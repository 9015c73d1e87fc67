// Subsonic flow over a smooth Gaussian bump y = 0.0625 exp(-25 x^2) on a wall, far field
// above (a closed channel would trap transverse acoustic waves), one layer of prisms in z. -setnumber h <size>
If (!Exists(h))
  h = 0.1;
EndIf
SetFactory("Built-in");
L = 1.5; H = 0.8;
n = 41;
For k In {0 : n - 1}
  x = -L + 2 * L * k / (n - 1);
  Point(100 + k) = {x, 0.0625 * Exp(-25 * x * x), 0, h};
EndFor
Point(1) = {L, H, 0, h}; Point(2) = {-L, H, 0, h};
Spline(1) = {100 : 100 + n - 1};
Line(2) = {100 + n - 1, 1}; Line(3) = {1, 2}; Line(4) = {2, 100};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};
v[] = Extrude {0, 0, h} { Surface{1}; Layers{1}; Recombine; };
Physical Surface("symmetry") = {1, v[0]};
Physical Surface("wall") = {v[2]};
Physical Surface("top") = {v[4]};
Physical Surface("outlet") = {v[3]};
Physical Surface("inlet") = {v[5]};
Physical Volume("fluid") = {v[1]};
