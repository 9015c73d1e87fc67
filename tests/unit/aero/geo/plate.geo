// Thin rectangular plate (chord 1 along x, thickness t along y, span b along z) standing on the
// plane z = 0 in a box far field: an all-moving fin (rotation about z) or a wing bending in y.
// Markers: fin (the plate's faces in the fluid), root (z = 0, a symmetry plane), farfield.
// -setnumber h <size at the plate> (default 0.05), -setnumber t <thickness> (default 0.06).
SetFactory("OpenCASCADE");
If (!Exists(h))
  h = 0.05;
EndIf
If (!Exists(t))
  t = 0.06;
EndIf
b = 1.0;
Box(1) = {-1.5, -1.5, 0, 4, 3, 2};
Box(2) = {0, -t / 2, 0, 1, t, b};
BooleanDifference(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };
eps = 1e-6;
root[] = Surface In BoundingBox{-2, -2, -eps, 3, 2, eps};
fin[] = Surface In BoundingBox{-eps, -t / 2 - eps, -eps, 1 + eps, t / 2 + eps, b + eps};
all[] = Surface{:};
far[] = all[];
far[] -= root[];
far[] -= fin[];
Physical Surface("root") = root[];
Physical Surface("fin") = fin[];
Physical Surface("farfield") = far[];
Physical Volume("fluid") = {3};
Field[1] = Distance;
Field[1].SurfacesList = {fin[]};
Field[2] = Threshold;
Field[2].InField = 1;
Field[2].SizeMin = h;
Field[2].SizeMax = 0.4;
Field[2].DistMin = 0.05;
Field[2].DistMax = 1.2;
Background Field = 2;
Mesh.MeshSizeExtendFromBoundary = 0;
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeFromCurvature = 0;
