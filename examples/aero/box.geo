// Benchmark mesh: unit box of tetrahedra, -setnumber h <size> (h 0.046: ~50k tets,
// 0.029: ~200k, 0.017: ~1M).
If (!Exists(h))
  h = 0.05;
EndIf
SetFactory("Built-in");
Point(1) = {0, 0, 0, h}; Point(2) = {1, 0, 0, h}; Point(3) = {1, 1, 0, h}; Point(4) = {0, 1, 0, h};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};
out[] = Extrude {0, 0, 1} { Surface{1}; };
Physical Surface("wall") = {1};
Physical Surface("farfield") = {out[0], out[2], out[3], out[4], out[5]};
Physical Volume("fluid") = {out[1]};
