// Bileaflet mechanical heart valve, 2D section (issue 19 D): a straight channel of half-width
// R (an idealized aorta, flow in +x) with two thin rigid plates, each on a hinge near one wall,
// meshed as one conforming mesh with a fluid region and a solid region (the plates' cells,
// used by the unified model; the partitioned model meshes only the fluid around them).
//
// Angle convention: theta is the plate's angle from the valve plane (the cross-section x =
// hinge_x): 0 spans the channel across the flow, 90 deg lies along it. The upper plate's
// mid-line runs from its outer end O through the hinge H to its tip T in the direction
// e = (sin theta, -cos theta); the lower plate is its mirror image in y = 0. The hinge sits
// on the mid-line, hinge_offset from the outer end, so that forward flow on the longer inner
// part opens the plate (theta grows) and backflow closes it.
//
// The plates are drawn at `angle`: the case draws them half-way between the stops, so that
// the mesh motion, which starts from this mesh, turns the plates by at most half the range
// either way (drawn at either stop, the linear smoother inverts cells before the other).
//
// Parameters (set from the case file's geometry.parameters): half_width, upstream, downstream
// (channel lengths before and after the hinge plane), hinge_x, hinge_y (upper hinge; the
// lower is at -hinge_y), leaflet_length, leaflet_thickness, hinge_offset, angle [deg]; h, the
// cell size far from the plates; h_leaflet, the size on them, growing to h over h_distance.
SetFactory("OpenCASCADE");
DefineConstant[ half_width = {0.0125, Name "Parameters/half_width"} ];
DefineConstant[ upstream = {0.05, Name "Parameters/upstream"} ];
DefineConstant[ downstream = {0.15, Name "Parameters/downstream"} ];
DefineConstant[ hinge_x = {0.0, Name "Parameters/hinge_x"} ];
DefineConstant[ hinge_y = {0.0095, Name "Parameters/hinge_y"} ];
DefineConstant[ leaflet_length = {0.010, Name "Parameters/leaflet_length"} ];
DefineConstant[ leaflet_thickness = {0.0008, Name "Parameters/leaflet_thickness"} ];
DefineConstant[ hinge_offset = {0.002, Name "Parameters/hinge_offset"} ];
DefineConstant[ angle = {30.0, Name "Parameters/angle"} ];
DefineConstant[ h = {0.0025, Name "Parameters/h"} ];
DefineConstant[ h_leaflet = {0.0004, Name "Parameters/h_leaflet"} ];
DefineConstant[ h_distance = {0.008, Name "Parameters/h_distance"} ];

R = half_width; L = leaflet_length; t = leaflet_thickness; a = hinge_offset;
th = angle * Pi / 180;

Rectangle(1) = {hinge_x - upstream, -R, 0, upstream + downstream, 2 * R};
// Each plate: a rectangle along +x with the hinge at the origin, turned so that +x becomes
// its e, then moved to its hinge.
Rectangle(2) = {-a, -t / 2, 0, L, t};
Rotate {{0, 0, 1}, {0, 0, 0}, th - Pi / 2} { Surface{2}; }
Translate {hinge_x, hinge_y, 0} { Surface{2}; }
Rectangle(3) = {-a, -t / 2, 0, L, t};
Rotate {{0, 0, 1}, {0, 0, 0}, Pi / 2 - th} { Surface{3}; }
Translate {hinge_x, -hinge_y, 0} { Surface{3}; }
BooleanFragments{ Surface{1}; Delete; }{ Surface{2, 3}; Delete; }

// The upper plate's bounding box (corners O +- t/2 n, T +- t/2 n with n = (cos, sin)); the
// lower plate's is its mirror image.
ex = Sin(th); ey = -Cos(th); nx = Cos(th); ny = Sin(th); m = 1e-5;
xo = hinge_x - a * ex; yo = hinge_y - a * ey;
xt = hinge_x + (L - a) * ex; yt = hinge_y + (L - a) * ey;
x_lo = xo - t / 2 * Fabs(nx) - m; x_hi = xt + t / 2 * Fabs(nx) + m;
y_lo = yt - t / 2 * Fabs(ny) - m; y_hi = yo + t / 2 * Fabs(ny) + m;
upper() = Surface In BoundingBox{x_lo, y_lo, -1, x_hi, y_hi, 1};
lower() = Surface In BoundingBox{x_lo, -y_hi, -1, x_hi, -y_lo, 1};
plates() = upper();
plates() += lower();
fluid() = Surface{:};
fluid() -= plates();
// The hinge points are mesh vertices inside the plates: the unified model holds its rotation
// axis there (unified/hinge_constraint.hpp). The plates' boundary meshes do not change by it;
// gmsh's triangulation of the fluid region does, slightly (level 0: 2990 fluid cells for 2996).
hinge_upper = newp; Point(hinge_upper) = {hinge_x, hinge_y, 0};
hinge_lower = newp; Point(hinge_lower) = {hinge_x, -hinge_y, 0};
Point{hinge_upper} In Surface{upper(0)};
Point{hinge_lower} In Surface{lower(0)};
leaflet_1() = Abs(Boundary{ Surface{upper()}; });
leaflet_2() = Abs(Boundary{ Surface{lower()}; });

e = 1e-6;
x0 = hinge_x - upstream; x1 = hinge_x + downstream;
Physical Surface("fluid", 1) = fluid();
Physical Surface("solid", 2) = plates();
Physical Curve("inlet", 11) = Curve In BoundingBox{x0 - e, -R - e, -1, x0 + e, R + e, 1};
Physical Curve("outlet", 12) = Curve In BoundingBox{x1 - e, -R - e, -1, x1 + e, R + e, 1};
Physical Curve("wall", 13) = Curve In BoundingBox{x0 - e, -R - e, -1, x1 + e, -R + e, 1};
Physical Curve("wall", 13) += Curve In BoundingBox{x0 - e, R - e, -1, x1 + e, R + e, 1};
Physical Curve("leaflet_1", 14) = leaflet_1();
Physical Curve("leaflet_2", 15) = leaflet_2();

// Cell size: h_leaflet on the plates, growing to h over h_distance away from them.
Field[1] = Distance;
Field[1].CurvesList = {leaflet_1(), leaflet_2()};
Field[1].NumPointsPerCurve = 200;
Field[2] = Threshold;
Field[2].InField = 1;
Field[2].SizeMin = h_leaflet;
Field[2].SizeMax = h;
Field[2].DistMin = 0.0;
Field[2].DistMax = h_distance;
Background Field = 2;
Mesh.MeshSizeExtendFromBoundary = 0;
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeFromCurvature = 0;
