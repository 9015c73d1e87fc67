// Quasi-2D plate section with a boundary layer: plate chord 1 (x), thickness t (y), in a box,
// quad boundary-layer cells graded from first height h1 by ratio 1.2 (aspect ratio up to
// ~ h / h1), triangles outside; one layer extruded in z (hexes and prisms).
// Markers: plate, sides (z = 0 and z = dz, symmetry planes), farfield.
// -setnumber h1 <first layer height> (default 1e-3), -setnumber h <size at the plate> (0.04).
SetFactory("Built-in");
If (!Exists(h1))
  h1 = 1e-3;
EndIf
If (!Exists(h))
  h = 0.04;
EndIf
t = 0.02;
dz = 0.05;
Point(1) = {0, -t / 2, 0, h}; Point(2) = {1, -t / 2, 0, h}; Point(3) = {1, t / 2, 0, h}; Point(4) = {0, t / 2, 0, h};
Point(5) = {-1.5, -1.5, 0, 0.4}; Point(6) = {2.5, -1.5, 0, 0.4}; Point(7) = {2.5, 1.5, 0, 0.4}; Point(8) = {-1.5, 1.5, 0, 0.4};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Line(5) = {5, 6}; Line(6) = {6, 7}; Line(7) = {7, 8}; Line(8) = {8, 5};
Curve Loop(1) = {5, 6, 7, 8};
Curve Loop(2) = {1, 2, 3, 4};
Plane Surface(1) = {1, 2};
Field[1] = BoundaryLayer;
Field[1].CurvesList = {1, 2, 3, 4};
Field[1].PointsList = {1, 2, 3, 4};
Field[1].Size = h1;
Field[1].Ratio = 1.2;
Field[1].Thickness = 0.06;
Field[1].Quads = 1;
BoundaryLayer Field = 1;
out[] = Extrude {0, 0, dz} { Surface{1}; Layers{1}; Recombine; };
Physical Surface("sides") = {1, out[0]};
Physical Surface("farfield") = {out[2], out[3], out[4], out[5]};
Physical Surface("plate") = {out[6], out[7], out[8], out[9]};
Physical Volume("fluid") = {out[1]};
