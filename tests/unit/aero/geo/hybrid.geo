// Hexahedra and prisms in one conforming mesh: a quad-recombined and a triangle surface
// extruded together in layers.
SetFactory("Built-in");
h = 0.25;
Point(1) = {0, 0, 0, h}; Point(2) = {1, 0, 0, h}; Point(3) = {2, 0, 0, h};
Point(4) = {2, 1, 0, h}; Point(5) = {1, 1, 0, h}; Point(6) = {0, 1, 0, h};
Line(1) = {1, 2}; Line(2) = {2, 5}; Line(3) = {5, 6}; Line(4) = {6, 1};
Line(5) = {2, 3}; Line(6) = {3, 4}; Line(7) = {4, 5};
Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};
Curve Loop(2) = {5, 6, 7, -2}; Plane Surface(2) = {2};
Transfinite Curve{1, 2, 3, 4} = 5;
Transfinite Surface{1};
Recombine Surface{1};
a[] = Extrude {0, 0, 0.5} { Surface{1}; Layers{3}; Recombine; };
b[] = Extrude {0, 0, 0.5} { Surface{2}; Layers{3}; Recombine; };
Physical Surface("bottom") = {1, 2};
Physical Surface("top") = {a[0], b[0]};
Physical Surface("sides") = {a[2], a[4], a[5], b[2], b[3], b[4]};
Physical Volume("fluid") = {a[1], b[1]};
