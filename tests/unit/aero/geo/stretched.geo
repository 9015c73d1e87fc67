// Badly stretched box: cells graded by 1.35 per layer towards z = 0 (aspect ratio ~1e3),
// tetrahedra from transfinite hexes split by gmsh; plus a skewed top.
SetFactory("Built-in");
Point(1) = {0, 0, 0}; Point(2) = {1, 0, 0}; Point(3) = {1, 1, 0}; Point(4) = {0, 1, 0};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};
Transfinite Curve{1, 2, 3, 4} = 6;
Transfinite Surface{1};
out[] = Extrude {0.2, 0.1, 1} { Surface{1}; Layers{ {1,1,1,1,1,1,1,1,1,1,1,1,1,1,1,1,1,1,1,1,1,1,1,1},
  {0.000135, 0.000318, 0.000565, 0.000898, 0.001348, 0.001955, 0.002775, 0.003882, 0.005376, 0.007393,
   0.010116, 0.013792, 0.018755, 0.025454, 0.034500, 0.046710, 0.063195, 0.085450, 0.115493, 0.156052,
   0.210805, 0.284722, 0.384510, 1.0} }; };
Physical Surface("bottom") = {1};
Physical Surface("top") = {out[0]};
Physical Surface("sides") = {out[2], out[3], out[4], out[5]};
Physical Volume("fluid") = {out[1]};
