// Aero mesh of the panel-flutter test: the strip 0 <= x <= a, -b/2 <= y <= b/2 of panel.fe as the
// bottom face (marker "panel") of a box of air above it (z up to H; the sides y = -b/2, b/2
// "symmetry", the rest "farfield"), 50 hexahedra along x so that the wall nodes lie at the
// strip's FE nodes. Piston theory uses the wall only.
SetFactory("Built-in");
a = 0.5; b = 0.05; H = 0.05; n = 50;
Point(1) = {0, -b / 2, 0}; Point(2) = {a, -b / 2, 0}; Point(3) = {a, b / 2, 0}; Point(4) = {0, b / 2, 0};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};
Transfinite Curve{1, 3} = n + 1; Transfinite Curve{2, 4} = 2;
Transfinite Surface{1}; Recombine Surface{1};
out[] = Extrude {0, 0, H} { Surface{1}; Layers{1}; Recombine; };
Physical Surface("panel") = {1};
Physical Surface("symmetry") = {out[2], out[4]};  // the strip's sides (an infinitely wide plate)
Physical Surface("farfield") = {out[0], out[3], out[5]};
Physical Volume("air") = {out[1]};
