// The 4 % diamond airfoil of bench/aero/diamond_slab.geo (chord 1, sharp leading and trailing
// edges and ridges) in a smaller box, one layer of prisms in z with symmetry planes on both
// sides: sharp edges on prisms and quadrilateral wall faces. -setnumber h <size at the body>
If (!Exists(h))
  h = 0.05;
EndIf
SetFactory("Built-in");
t = 0.04; w = 0.05; hf = 4 * h;
Point(1) = {-0.3, -0.4, 0, hf}; Point(2) = {1.4, -0.4, 0, hf};
Point(3) = {1.4, 0.4, 0, hf}; Point(4) = {-0.3, 0.4, 0, hf};
Point(11) = {0, 0, 0, h}; Point(12) = {0.5, t / 2, 0, h}; Point(13) = {1, 0, 0, h}; Point(14) = {0.5, -t / 2, 0, h};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Line(11) = {11, 12}; Line(12) = {12, 13}; Line(13) = {13, 14}; Line(14) = {14, 11};
Curve Loop(1) = {1, 2, 3, 4}; Curve Loop(2) = {11, 12, 13, 14};
Plane Surface(1) = {1, 2};
v[] = Extrude {0, 0, w} { Surface{1}; Layers{1}; Recombine; };
Physical Surface("symmetry") = {1, v[0]};
Physical Surface("farfield") = {v[2], v[4]};
Physical Surface("outlet") = {v[3]};
Physical Surface("inlet") = {v[5]};
Physical Surface("body") = {v[6], v[7], v[8], v[9]};
Physical Volume("fluid") = {v[1]};
