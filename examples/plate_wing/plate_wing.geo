// Plate-like half wing for the aero FMU's default resources and the coupled example: a
// rectangular wing of chord 0.3 m and span 1 m with a 4 % diamond (double-wedge) section,
// sharp leading and trailing edges, root on the symmetry plane y = 0, in a box far field.
// Geometry frame: x from the leading edge to the trailing edge, y along the span (right wing),
// z up; the body frame is then geometry.axes = "-x +y -z" (docs/conventions.md).
// Markers: wall, farfield, symmetry.   gmsh -3 plate_wing.geo -format msh41 -o plate_wing.msh
// -setnumber flap 1: the rear half of the section (x > c/2, hinged at the ridge) is marker "flap".
SetFactory("OpenCASCADE");
If (!Exists(hb)) hb = 0.05; EndIf
If (!Exists(hf)) hf = 0.4; EndIf
If (!Exists(flap)) flap = 0; EndIf
c = 0.3; span = 1.0; t = 0.04 * c;
xmin = -0.6; xmax = 1.2; ymax = 1.6; zmin = -0.8; zmax = 0.8;
Box(1) = {xmin, 0, zmin, xmax - xmin, ymax, zmax - zmin};
Point(101) = {0, 0, 0}; Point(102) = {c / 2, 0, t / 2}; Point(103) = {c, 0, 0}; Point(104) = {c / 2, 0, -t / 2};
Line(101) = {101, 102}; Line(102) = {102, 103}; Line(103) = {103, 104}; Line(104) = {104, 101};
Curve Loop(101) = {101, 102, 103, 104}; Plane Surface(101) = {101};
w[] = Extrude{0, span, 0}{ Surface{101}; };
BooleanDifference(3) = { Volume{1}; Delete; }{ Volume{w[1]}; Delete; };
eps = 1e-6;
ssym[] = Surface In BoundingBox{xmin - eps, -eps, zmin - eps, xmax + eps, eps, zmax + eps};
sbody[] = Surface In BoundingBox{-eps, -eps, -t, c + eps, span + eps, t};
sall[] = Surface{:};
ssym[] -= sbody[];
sfar[] = sall[];
sfar[] -= ssym[];
sfar[] -= sbody[];
If (flap)
  sflap[] = Surface In BoundingBox{c / 2 - eps, -eps, -t, c + eps, span + eps, t};
  swing[] = sbody[];
  swing[] -= sflap[];
  Physical Surface("wall") = swing[];
  Physical Surface("flap") = sflap[];
Else
  Physical Surface("wall") = sbody[];
EndIf
Physical Surface("symmetry") = ssym[];
Physical Surface("farfield") = sfar[];
Physical Volume("fluid") = {3};
Field[1] = Distance; Field[1].SurfacesList = {sbody[]};
Field[2] = Threshold; Field[2].InField = 1; Field[2].SizeMin = hb; Field[2].SizeMax = hf;
Field[2].DistMin = 0.02; Field[2].DistMax = 0.8;
Background Field = 2;
Mesh.MeshSizeExtendFromBoundary = 0; Mesh.MeshSizeFromPoints = 0; Mesh.MeshSizeFromCurvature = 0;
Mesh.Algorithm3D = 1;
