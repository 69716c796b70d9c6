// Turek & Hron (2006) FSI benchmark geometry: a 2.5 x 0.41 channel with a rigid cylinder
// (centre (0.2, 0.2), radius 0.05) and an elastic flag (0.35 x 0.02) behind it, meshed as one
// conforming mesh with a fluid and a solid region. Every strategy uses this one mesh: the
// unified solver all of it, the partitioned fluid and solid solvers their regions (the CFD
// cases treat the flag as rigid by using only the fluid region).
//
// Parameters (set from the case file's geometry.parameters), sizes in m:
//   h           the cell size far from the body;
//   h_body      the size on the cylinder and the flag (the default of the next two);
//   h_cylinder  the size on the cylinder;
//   h_flag      the size on the flag (its thickness is 0.02: 0.02 / h_flag cells across);
//   body_distance  how far from the cylinder and the flag the size grows to h;
//   h_wake      the size in the wake, the band of half-height wake_half_height behind the flag
//               from its tip to wake_length downstream (h: no wake band); it grows to h over
//               body_distance around the band.
SetFactory("OpenCASCADE");
DefineConstant[ h = {0.04, Name "Parameters/h"} ];
DefineConstant[ h_body = {0.008, Name "Parameters/h_body"} ];
DefineConstant[ h_cylinder = {h_body, Name "Parameters/h_cylinder"} ];
DefineConstant[ h_flag = {h_body, Name "Parameters/h_flag"} ];
DefineConstant[ body_distance = {0.1, Name "Parameters/body_distance"} ];
DefineConstant[ h_wake = {h, Name "Parameters/h_wake"} ];
DefineConstant[ wake_length = {0.5, Name "Parameters/wake_length"} ];
DefineConstant[ wake_half_height = {0.05, Name "Parameters/wake_half_height"} ];

L = 2.5; H = 0.41; xc = 0.2; yc = 0.2; r = 0.05;
flag_end = 0.6; flag_half = 0.01;

Rectangle(1) = {0, 0, 0, L, H};
Disk(2) = {xc, yc, 0, r};
Rectangle(3) = {xc, yc - flag_half, 0, flag_end - xc, 2 * flag_half};
channel() = BooleanDifference{ Surface{1}; Delete; }{ Surface{2}; };
flag() = BooleanDifference{ Surface{3}; Delete; }{ Surface{2}; Delete; };
BooleanFragments{ Surface{channel()}; Delete; }{ Surface{flag()}; Delete; }

e = 1e-4;
solid() = Surface In BoundingBox{xc, yc - flag_half - e, -1, flag_end + e, yc + flag_half + e, 1};
all() = Surface{:};
fluid() = all();
fluid() -= solid();

clamp() = Curve In BoundingBox{xc + r - 0.002, yc - flag_half - e, -1, xc + r + e, yc + flag_half + e, 1};
flag_curves() = Curve In BoundingBox{xc, yc - flag_half - e, -1, flag_end + e, yc + flag_half + e, 1};
interface() = flag_curves();
interface() -= clamp();
body() = Curve In BoundingBox{xc - r - e, yc - r - e, -1, xc + r + e, yc + r + e, 1};
cylinder() = body();
cylinder() -= clamp();
cylinder() -= interface();

Physical Surface("fluid", 1) = fluid();
Physical Surface("solid", 2) = solid();
Physical Curve("inlet", 11) = Curve In BoundingBox{-e, -e, -1, e, H + e, 1};
Physical Curve("outlet", 12) = Curve In BoundingBox{L - e, -e, -1, L + e, H + e, 1};
Physical Curve("walls", 13) = Curve In BoundingBox{-e, -e, -1, L + e, e, 1};
Physical Curve("walls", 13) += Curve In BoundingBox{-e, H - e, -1, L + e, H + e, 1};
Physical Curve("cylinder", 14) = cylinder();
Physical Curve("interface", 15) = interface();
Physical Curve("clamp", 16) = clamp();

// Cell size: the smallest of three fields, each growing linearly to h over body_distance:
// h_cylinder on the cylinder, h_flag on the flag, h_wake in the band behind the flag.
Field[1] = Distance;
Field[1].CurvesList = {cylinder()};
Field[1].NumPointsPerCurve = 200;
Field[2] = Threshold;
Field[2].InField = 1;
Field[2].SizeMin = h_cylinder;
Field[2].SizeMax = h;
Field[2].DistMin = 0.0;
Field[2].DistMax = body_distance;
Field[3] = Distance;
Field[3].CurvesList = {interface(), clamp()};
Field[3].NumPointsPerCurve = 200;
Field[4] = Threshold;
Field[4].InField = 3;
Field[4].SizeMin = h_flag;
Field[4].SizeMax = h;
Field[4].DistMin = 0.0;
Field[4].DistMax = body_distance;
Field[5] = Box;
Field[5].VIn = h_wake;
Field[5].VOut = h;
Field[5].XMin = flag_end;
Field[5].XMax = flag_end + wake_length;
Field[5].YMin = yc - wake_half_height;
Field[5].YMax = yc + wake_half_height;
Field[5].Thickness = body_distance;
Field[6] = Min;
Field[6].FieldsList = {2, 4, 5};
Background Field = 6;
Mesh.MeshSizeExtendFromBoundary = 0;
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeFromCurvature = 0;
