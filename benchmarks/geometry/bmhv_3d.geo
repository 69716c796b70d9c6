// Bileaflet mechanical heart valve in 3D (the valve paper, seeds/000, §4.2; issue 23): two
// semicircular discs of finite thickness on hinge axes in an idealized aorta, a straight
// cylinder of radius R along +x, with no housing and no contact between the leaflets; one
// conforming mesh with a fluid region and a solid region (the discs' cells, used by the unified
// model; the partitioned model meshes only the fluid around them).
//
// The section z = 0 is the 2D case's (benchmarks/geometry/bmhv_2d.geo) with the same angle
// convention: theta is the disc's angle from the valve plane x = hinge_x (0 across the flow,
// 90 deg along it). Leaflet 1's hinge axis is the line through (hinge_x, hinge_y, 0) along z;
// its mid-plane contains the axis and e = (sin theta, -cos theta, 0), the direction from the
// outer end through the hinge to the straight edge; leaflet 2 is its mirror image in y = 0.
// Each disc is the half of a circle of radius leaflet_radius whose straight edge (the
// diameter, along z) is nearest the aorta's axis and whose arc faces the wall; its section at
// z = 0 is a plate of length leaflet_radius with the hinge hinge_offset from its outer end, as
// in 2D. The hinge axis crosses the disc as a chord of half-length
// c = sqrt(r^2 - (r - hinge_offset)^2); that chord is embedded in the disc's mid-plane (its
// mesh vertices are the rotation axis the unified model holds, unified/hinge_constraint.hpp; the
// paper fixes "two edge points of each leaflet", its ends).
//
// What differs from 2D, and why: a disc of the 2D plate's length 10 mm hinged 3 mm from the wall
// (hinge_y 9.5 mm) crosses the wall of a 12.5 mm aorta once open (its straight edge's ends lie
// 10 mm off the section, at radius 13.8 mm). The 3D defaults take leaflet_radius 7.5 mm and
// hinge_y 7 mm, which leave at least 2.2 mm to the wall and 4 mm between the discs at every
// angle between the stops (30 and 85 deg; the 2D plates' tips close to 4.7 mm apart); the tests
// check both. With the discs closer (radius 8.5 mm, hinge_y 6.5 mm: 1.3 mm apart when closed)
// the linear smoother, turning the drawn mesh to the closed stop, inverts a cell between the
// discs' straight edges. The aorta is shortened to
// 1 D upstream and 3 D downstream of the hinge plane (2D: 2 D and 6 D), for the cost of 3D.
//
// The discs are drawn at `angle` (the case draws them half-way between the stops, as in 2D).
// Parameters (geometry.parameters): half_width (R), upstream, downstream, hinge_x, hinge_y,
// leaflet_radius, leaflet_thickness, hinge_offset, angle [deg]; h, the cell size far from the
// discs; h_leaflet, the size on them, growing to h over h_distance.
// Groups: inlet, outlet, wall, leaflet_1, leaflet_2 (each disc's whole boundary), fluid, solid.
SetFactory("OpenCASCADE");
DefineConstant[ half_width = {0.0125, Name "Parameters/half_width"} ];
DefineConstant[ upstream = {0.025, Name "Parameters/upstream"} ];
DefineConstant[ downstream = {0.075, Name "Parameters/downstream"} ];
DefineConstant[ hinge_x = {0.0, Name "Parameters/hinge_x"} ];
DefineConstant[ hinge_y = {0.007, Name "Parameters/hinge_y"} ];
DefineConstant[ leaflet_radius = {0.0075, Name "Parameters/leaflet_radius"} ];
DefineConstant[ leaflet_thickness = {0.0008, Name "Parameters/leaflet_thickness"} ];
DefineConstant[ hinge_offset = {0.002, Name "Parameters/hinge_offset"} ];
DefineConstant[ angle = {57.5, Name "Parameters/angle"} ];
DefineConstant[ h = {0.003, Name "Parameters/h"} ];
DefineConstant[ h_leaflet = {0.0008, Name "Parameters/h_leaflet"} ];
DefineConstant[ h_distance = {0.006, Name "Parameters/h_distance"} ];

R = half_width; r = leaflet_radius; t = leaflet_thickness; a = hinge_offset;
th = angle * Pi / 180;
If (a <= 0 || a >= r)
  Error("bmhv_3d.geo: hinge_offset = %g must lie in (0, leaflet_radius = %g)", a, r);
EndIf
c = Sqrt(r * r - (r - a) * (r - a));
x0 = hinge_x - upstream; x1 = hinge_x + downstream;

aorta = newv; Cylinder(aorta) = {x0, 0, 0, upstream + downstream, 0, 0, R};
// Each disc in its own frame (hinge at the origin, e along +x, the mid-plane y = 0): the circle
// of radius r centred on the straight edge at x = r - a, cut to x <= r - a; then turned so that
// +x becomes its e and moved to its hinge. Turns about z leave the axis (the z line) in place.
big = 4 * r;
disc1 = newv; Cylinder(disc1) = {r - a, -t / 2, 0, 0, t, 0, r};
half1 = newv; Box(half1) = {r - a - big, -t, -big / 2, big, 2 * t, big};
leaf1[] = BooleanIntersection{ Volume{disc1}; Delete; }{ Volume{half1}; Delete; };
Rotate {{0, 0, 1}, {0, 0, 0}, th - Pi / 2} { Volume{leaf1[]}; }
Translate {hinge_x, hinge_y, 0} { Volume{leaf1[]}; }
disc2 = newv; Cylinder(disc2) = {r - a, -t / 2, 0, 0, t, 0, r};
half2 = newv; Box(half2) = {r - a - big, -t, -big / 2, big, 2 * t, big};
leaf2[] = BooleanIntersection{ Volume{disc2}; Delete; }{ Volume{half2}; Delete; };
Rotate {{0, 0, 1}, {0, 0, 0}, Pi / 2 - th} { Volume{leaf2[]}; }
Translate {hinge_x, -hinge_y, 0} { Volume{leaf2[]}; }
// The hinge chords, embedded by the fragments (their ends become vertices of the discs' rims).
p1a = newp; Point(p1a) = {hinge_x, hinge_y, -c};
p1b = newp; Point(p1b) = {hinge_x, hinge_y, c};
axis1 = newl; Line(axis1) = {p1a, p1b};
p2a = newp; Point(p2a) = {hinge_x, -hinge_y, -c};
p2b = newp; Point(p2b) = {hinge_x, -hinge_y, c};
axis2 = newl; Line(axis2) = {p2a, p2b};
BooleanFragments{ Volume{aorta}; Delete; }{ Volume{leaf1[], leaf2[]}; Curve{axis1, axis2}; Delete; }

// Find the pieces again by where they lie: each disc in the half y > 0 or y < 0 within the
// hinge plane's neighbourhood (the discs reach at most r from the hinge).
e = 1e-6;
upper[] = Volume In BoundingBox{hinge_x - r - t - e, e, -r - e, hinge_x + r + t + e, R + e, r + e};
lower[] = Volume In BoundingBox{hinge_x - r - t - e, -R - e, -r - e, hinge_x + r + t + e, -e, r + e};
fluid[] = Volume{:};
fluid[] -= upper[];
fluid[] -= lower[];
If (#fluid[] != 1 || #upper[] != 1 || #lower[] != 1)
  Error("bmhv_3d.geo: expected one fluid volume and two discs, got %g, %g and %g (do the discs cross the wall?)",
        #fluid[], #upper[], #lower[]);
EndIf
leaflet_1[] = Abs(Boundary{ Volume{upper[]}; });
leaflet_2[] = Abs(Boundary{ Volume{lower[]}; });
inlet[] = Surface In BoundingBox{x0 - e, -R - e, -R - e, x0 + e, R + e, R + e};
outlet[] = Surface In BoundingBox{x1 - e, -R - e, -R - e, x1 + e, R + e, R + e};
wall[] = Abs(Boundary{ Volume{fluid[]}; });
wall[] -= leaflet_1[];
wall[] -= leaflet_2[];
wall[] -= inlet[];
wall[] -= outlet[];

Physical Volume("fluid", 1) = {fluid[]};
Physical Volume("solid", 2) = {upper[], lower[]};
Physical Surface("inlet", 11) = {inlet[]};
Physical Surface("outlet", 12) = {outlet[]};
Physical Surface("wall", 13) = {wall[]};
Physical Surface("leaflet_1", 14) = {leaflet_1[]};
Physical Surface("leaflet_2", 15) = {leaflet_2[]};

// Cell size: h_leaflet on the discs, growing to h over h_distance away from them.
Field[1] = Distance;
Field[1].SurfacesList = {leaflet_1[], leaflet_2[]};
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
