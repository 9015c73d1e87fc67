// Supersonic compression corner: flat wall to x = 0.5, then a 10 degree ramp; one layer of
// prisms in z (symmetry planes), so the flow is two-dimensional. -setnumber h <size>
If (!Exists(h))
  h = 0.025;
EndIf
SetFactory("Built-in");
t = Tan(10 * Pi / 180);
Point(1) = {0, 0, 0, h}; Point(2) = {0.5, 0, 0, h}; Point(3) = {1.5, t, 0, h};
Point(4) = {1.5, 1, 0, h}; Point(5) = {0, 1, 0, h};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 5}; Line(5) = {5, 1};
Curve Loop(1) = {1, 2, 3, 4, 5};
Plane Surface(1) = {1};
v[] = Extrude {0, 0, h} { Surface{1}; Layers{1}; Recombine; };
Physical Surface("symmetry") = {1, v[0]};
Physical Surface("wall") = {v[2], v[3]};
Physical Surface("outflow") = {v[4]};
Physical Surface("top") = {v[5]};
Physical Surface("inflow") = {v[6]};
Physical Volume("fluid") = {v[1]};
