// Shock tube x in [0, 1] with a square section of one cell: N hexahedra along x.
If (!Exists(N))
  N = 50;
EndIf
SetFactory("Built-in");
h = 1.0 / N;
Point(1) = {0, 0, 0}; Point(2) = {1, 0, 0};
Line(1) = {1, 2};
Transfinite Curve{1} = N + 1;
s[] = Extrude {0, h, 0} { Curve{1}; Layers{1}; Recombine; };
v[] = Extrude {0, 0, h} { Surface{s[1]}; Layers{1}; Recombine; };
e = 1e-6;
Physical Surface("left") = Surface In BoundingBox{-e, -e, -e, e, h + e, h + e};
Physical Surface("right") = Surface In BoundingBox{1 - e, -e, -e, 1 + e, h + e, h + e};
Physical Surface("sides") = {s[1], v[0], v[2], v[4]};
Physical Volume("fluid") = {v[1]};
