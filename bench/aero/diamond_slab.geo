// The 2D section of ../shared/bench/diamond-wing-m2/wing.geo as a slab: the 4 % diamond airfoil
// (chord 1, sharp edges) extruded through the whole box thickness w, symmetry planes at z = 0 and
// z = w. The flow is two-dimensional, so the drag per unit span is exact shock-expansion theory
// (tests/unit/aero, docs/aero.md), independent of any CFD code. Same box in x and y, same
// physical names and size fields (hb on the body, hf far) as wing.geo; ybox sets the box half height.
SetFactory("OpenCASCADE");
If (!Exists(hb)) hb = 0.03; EndIf
If (!Exists(hf)) hf = 0.12; EndIf
If (!Exists(w)) w = 0.1; EndIf
If (!Exists(ybox)) ybox = 0.5; EndIf
xmin=-0.3; xmax=1.6; ymin=-ybox; ymax=ybox; zmax=w; t=0.04;
Box(1) = {xmin, ymin, 0, xmax-xmin, ymax-ymin, w};
Point(101) = {0,0,0}; Point(102) = {0.5,t/2,0}; Point(103) = {1,0,0}; Point(104) = {0.5,-t/2,0};
Line(101)={101,102}; Line(102)={102,103}; Line(103)={103,104}; Line(104)={104,101};
Curve Loop(101)={101,102,103,104}; Plane Surface(101)={101};
s[] = Extrude{0,0,w}{ Surface{101}; };
BooleanDifference(3) = { Volume{1}; Delete; }{ Volume{s[1]}; Delete; };
eps=1e-6;
sin[]  = Surface In BoundingBox{xmin-eps,ymin-eps,-eps, xmin+eps,ymax+eps,w+eps};
sout[] = Surface In BoundingBox{xmax-eps,ymin-eps,-eps, xmax+eps,ymax+eps,w+eps};
ssym0[] = Surface In BoundingBox{xmin-eps,ymin-eps,-eps, xmax+eps,ymax+eps,eps};
ssym1[] = Surface In BoundingBox{xmin-eps,ymin-eps,w-eps, xmax+eps,ymax+eps,w+eps};
sbot[] = Surface In BoundingBox{xmin-eps,ymin-eps,-eps, xmax+eps,ymin+eps,w+eps};
stop[] = Surface In BoundingBox{xmin-eps,ymax-eps,-eps, xmax+eps,ymax+eps,w+eps};
sbody[] = Surface In BoundingBox{-eps,-t,-eps, 1+eps,t,w+eps};
ssym0[] -= sbody[]; ssym1[] -= sbody[];
Physical Surface("inlet") = sin[];
Physical Surface("outlet") = sout[];
Physical Surface("symmetry") = {ssym0[], ssym1[]};
Physical Surface("farfield") = {sbot[], stop[]};
Physical Surface("body") = sbody[];
Physical Volume("fluid") = {3};
Field[1] = Distance; Field[1].SurfacesList = {sbody[]};
Field[2] = Threshold; Field[2].InField = 1; Field[2].SizeMin = hb; Field[2].SizeMax = hf;
Field[2].DistMin = 0.02; Field[2].DistMax = 0.5;
Background Field = 2;
Mesh.MeshSizeExtendFromBoundary = 0; Mesh.MeshSizeFromPoints = 0; Mesh.MeshSizeFromCurvature = 0;
Mesh.Algorithm3D = 1;
// -setnumber edges 1: refine at the sharp edges (edge_refine.geo, sizes he and re).
If (Exists(edges))
  Include "edge_refine.geo";
EndIf
