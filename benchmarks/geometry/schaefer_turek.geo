// Schäfer & Turek (1996) "flow around a cylinder" benchmark geometry (2D-1, 2D-2, 2D-3): a
// 2.2 x 0.41 channel with a cylinder of radius 0.05 centred at (0.2, 0.2) — slightly off the
// channel's axis, which is what gives 2D-1 its small lift.
//
// Parameters (set from the case file's geometry.parameters): h, the cell size far from the
// cylinder; h_body, the size on it.
SetFactory("OpenCASCADE");
DefineConstant[ h = {0.04, Name "Parameters/h"} ];
DefineConstant[ h_body = {0.008, Name "Parameters/h_body"} ];

L = 2.2; H = 0.41; xc = 0.2; yc = 0.2; r = 0.05;

Rectangle(1) = {0, 0, 0, L, H};
Disk(2) = {xc, yc, 0, r};
channel() = BooleanDifference{ Surface{1}; Delete; }{ Surface{2}; Delete; };

e = 1e-4;
Physical Surface("fluid", 1) = channel();
Physical Curve("inlet", 11) = Curve In BoundingBox{-e, -e, -1, e, H + e, 1};
Physical Curve("outlet", 12) = Curve In BoundingBox{L - e, -e, -1, L + e, H + e, 1};
Physical Curve("walls", 13) = Curve In BoundingBox{-e, -e, -1, L + e, e, 1};
Physical Curve("walls", 13) += Curve In BoundingBox{-e, H - e, -1, L + e, H + e, 1};
Physical Curve("cylinder", 14) = Curve In BoundingBox{xc - r - e, yc - r - e, -1, xc + r + e, yc + r + e, 1};

// Cell size: h_body on the cylinder, growing to h over 0.1 away from it.
Field[1] = Distance;
Field[1].CurvesList = {Curve In BoundingBox{xc - r - e, yc - r - e, -1, xc + r + e, yc + r + e, 1}};
Field[1].NumPointsPerCurve = 200;
Field[2] = Threshold;
Field[2].InField = 1;
Field[2].SizeMin = h_body;
Field[2].SizeMax = h;
Field[2].DistMin = 0.0;
Field[2].DistMax = 0.1;
Background Field = 2;
Mesh.MeshSizeExtendFromBoundary = 0;
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeFromCurvature = 0;
