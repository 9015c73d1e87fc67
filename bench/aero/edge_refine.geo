// Included after wing.geo or diamond_slab.geo: cell size he (default hb/3) within he of the
// sharp edges where the wall pressure jumps (leading and trailing edges, the ridges at mid-chord,
// and the tip's outline when the wing has one), growing to the size field of the including file
// at distance re. A vertex-centred scheme has one unknown at such an edge, whose control volume
// straddles the jump: the drag error there is first order in the edge cell size (docs/aero.md).
If (!Exists(he)) he = hb/3; EndIf
If (!Exists(re)) re = 0.05; EndIf
If (!Exists(span)) span = w; EndIf
cedge[] = Curve In BoundingBox{-eps,-eps,-eps, eps,eps,span+eps};           // leading edge
cedge[] += Curve In BoundingBox{1-eps,-eps,-eps, 1+eps,eps,span+eps};       // trailing edge
cedge[] += Curve In BoundingBox{0.5-eps,-t,-eps, 0.5+eps,t,span+eps};       // ridges
If (span < zmax - eps)
  cedge[] += Curve In BoundingBox{-eps,-t,span-eps, 1+eps,t,span+eps};      // tip outline
EndIf
Field[3] = Distance; Field[3].CurvesList = {cedge[]};
Field[4] = Threshold; Field[4].InField = 3; Field[4].SizeMin = he; Field[4].SizeMax = hf;
Field[4].DistMin = he; Field[4].DistMax = re;
Field[5] = Min; Field[5].FieldsList = {2, 4};
Background Field = 5;
