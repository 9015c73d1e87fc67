// AGARD 445.6 wing (Yates, AGARD-R-765): NACA 65A004 sections, root chord 0.558698 m, tip chord
// 0.368198 m, semi-span 0.762 m, 45 deg quarter-chord sweep (../../../../shared/data/agard445:
// planform_corners.csv, naca65a004_agard_r765.csv; the trailing edge closed, its 0.018 % t/c
// dropped). x streamwise, y spanwise (root on the symmetry plane y = 0), z normal: alpha turns the
// flow in x-z. Half-space box far field, 4 root chords around the wing.
// -setnumber hb <surface size> -setnumber hf <far-field size>
SetFactory("OpenCASCADE");
If (!Exists(hb)) hb = 0.04; EndIf
If (!Exists(hf)) hf = 0.6; EndIf
cr = 0.558698; ct = 0.368198; span = 0.762; xtl = 0.809625;
xs[] = {1, 0.95, 0.9, 0.85, 0.8, 0.75, 0.7, 0.65, 0.6, 0.55, 0.5, 0.45, 0.4, 0.35, 0.3, 0.25, 0.2, 0.15, 0.1, 0.075, 0.05, 0.025, 0.0125, 0.0075, 0.005, 0, 0.005, 0.0075, 0.0125, 0.025, 0.05, 0.075, 0.1, 0.15, 0.2, 0.25, 0.3, 0.35, 0.4, 0.45, 0.5, 0.55, 0.6, 0.65, 0.7, 0.75, 0.8, 0.85, 0.9, 0.95};
zs[] = {0, 0.0025, 0.0049, 0.00729, 0.00967, 0.01195, 0.01402, 0.01586, 0.01743, 0.01868, 0.01954, 0.01996, 0.01997, 0.01962, 0.01892, 0.01788, 0.01645, 0.01459, 0.01213, 0.01059, 0.00875, 0.00647, 0.00469, 0.00368, 0.00304, 0, -0.00304, -0.00368, -0.00469, -0.00647, -0.00875, -0.01059, -0.01213, -0.01459, -0.01645, -0.01788, -0.01892, -0.01962, -0.01997, -0.01996, -0.01954, -0.01868, -0.01743, -0.01586, -0.01402, -0.01195, -0.00967, -0.00729, -0.0049, -0.0025};
n = #xs[];
For k In {0 : n - 1}
  Point(1000 + k) = {xs[k] * cr, 0, zs[k] * cr};
  Point(2000 + k) = {xtl + xs[k] * ct, span, zs[k] * ct};
EndFor
// One spline from the trailing edge over the leading edge to the last lower station, closed by a
// straight segment: smooth at the leading edge, a corner at the sharp trailing edge.
Spline(1) = {1000 : 1000 + n - 1};
Line(2) = {1000 + n - 1, 1000};
Spline(3) = {2000 : 2000 + n - 1};
Line(4) = {2000 + n - 1, 2000};
Wire(1) = {1, 2};
Wire(2) = {3, 4};
ThruSections(2) = {1, 2};
xmin = -2.0; xmax = 3.2; ymax = 2.0; zmin = -2.0; zmax = 2.0;
Box(1) = {xmin, 0, zmin, xmax - xmin, ymax, zmax - zmin};
BooleanDifference(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };
eps = 1e-6;
sbody[] = Surface In BoundingBox{-eps, -eps, -0.1, xtl + ct + eps, span + eps, 0.1};
sall[] = Surface In BoundingBox{xmin - eps, -eps, zmin - eps, xmax + eps, ymax + eps, zmax + eps};
ssym[] = Surface In BoundingBox{xmin - eps, -eps, zmin - eps, xmax + eps, eps, zmax + eps};
ssym[] -= sbody[];
sfar[] = sall[];
sfar[] -= sbody[];
sfar[] -= ssym[];
Physical Surface("wing") = sbody[];
Physical Surface("symmetry") = ssym[];
Physical Surface("farfield") = sfar[];
Physical Volume("fluid") = {3};
Field[1] = Distance; Field[1].SurfacesList = {sbody[]};
Field[2] = Threshold; Field[2].InField = 1; Field[2].SizeMin = hb; Field[2].SizeMax = hf;
Field[2].DistMin = 0.02; Field[2].DistMax = 1.5;
Background Field = 2;
Mesh.MeshSizeExtendFromBoundary = 0; Mesh.MeshSizeFromPoints = 0; Mesh.MeshSizeFromCurvature = 0;
Mesh.Algorithm3D = 1;
