// Unit cube of all four cell kinds: hexahedra (x < 0.5) and prisms (x > 0.5) below z = 0.5,
// tetrahedra above, pyramids where the tetrahedra meet the hexahedra's quads.
If (!Exists(h))
  h = 0.125;
EndIf
SetFactory("Built-in");
n = Round(0.5 / h);
Point(1) = {0, 0, 0, h}; Point(2) = {0.5, 0, 0, h}; Point(3) = {1, 0, 0, h};
Point(4) = {1, 1, 0, h}; Point(5) = {0.5, 1, 0, h}; Point(6) = {0, 1, 0, h};
Line(1) = {1, 2}; Line(2) = {2, 5}; Line(3) = {5, 6}; Line(4) = {6, 1};
Line(5) = {2, 3}; Line(6) = {3, 4}; Line(7) = {4, 5};
Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};
Curve Loop(2) = {5, 6, 7, -2}; Plane Surface(2) = {2};
Transfinite Curve{1, 3} = n + 1;
Transfinite Curve{2, 4} = 2 * n + 1;
Transfinite Surface{1};
Recombine Surface{1};
a[] = Extrude {0, 0, 0.5} { Surface{1}; Layers{n}; Recombine; };
b[] = Extrude {0, 0, 0.5} { Surface{2}; Layers{n}; Recombine; };
c[] = Extrude {0, 0, 0.5} { Surface{a[0]}; };
d[] = Extrude {0, 0, 0.5} { Surface{b[0]}; };
e = 1e-6;
Physical Surface("xmin") = Surface In BoundingBox{-e, -e, -e, e, 1 + e, 1 + e};
Physical Surface("xmax") = Surface In BoundingBox{1 - e, -e, -e, 1 + e, 1 + e, 1 + e};
Physical Surface("ymin") = Surface In BoundingBox{-e, -e, -e, 1 + e, e, 1 + e};
Physical Surface("ymax") = Surface In BoundingBox{-e, 1 - e, -e, 1 + e, 1 + e, 1 + e};
Physical Surface("zmin") = Surface In BoundingBox{-e, -e, -e, 1 + e, 1 + e, e};
Physical Surface("zmax") = Surface In BoundingBox{-e, -e, 1 - e, 1 + e, 1 + e, 1 + e};
Physical Volume("fluid") = {a[1], b[1], c[1], d[1]};
