// Unit cube of uniform structured cells, N per side: cells = 0 tetrahedra (extruded prisms split
// into three by gmsh), 1 prisms (triangles extruded), 2 hexahedra.
// -setnumber N <cells per side> -setnumber cells <0|1|2>
If (!Exists(N))
  N = 8;
EndIf
If (!Exists(cells))
  cells = 0;
EndIf
SetFactory("Built-in");
Point(1) = {0, 0, 0}; Point(2) = {1, 0, 0}; Point(3) = {1, 1, 0}; Point(4) = {0, 1, 0};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};
Transfinite Curve{1, 2, 3, 4} = N + 1;
Transfinite Surface{1};
If (cells == 2)
  Recombine Surface{1};
EndIf
If (cells == 0)
  out[] = Extrude {0, 0, 1} { Surface{1}; Layers{N}; };
Else
  out[] = Extrude {0, 0, 1} { Surface{1}; Layers{N}; Recombine; };
EndIf
Physical Surface("zmin") = {1};
Physical Surface("zmax") = {out[0]};
Physical Surface("ymin") = {out[2]};
Physical Surface("xmax") = {out[3]};
Physical Surface("ymax") = {out[4]};
Physical Surface("xmin") = {out[5]};
Physical Volume("fluid") = {out[1]};
