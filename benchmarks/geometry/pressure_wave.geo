// The pressure-wave added-mass test (after Formaggia, Gerbeau, Nobile & Quarteroni 2001) as a
// 2D planar channel: the lower half of a channel of length L and half-height R (the axis y = 0
// is a symmetry line), its elastic wall of thickness hs on top, meshed as one conforming mesh
// with a fluid and a solid region so that every strategy uses the same mesh.
//
//   y = R + hs  +--------------- outer_wall ---------------+
//          clamp|                  solid                   |clamp
//   y = R       +--------------- interface ----------------+
//         inlet |                  fluid                   | outlet
//   y = 0       +------------------ axis ------------------+
//              x = 0                                      x = L
//
// Structured (transfinite) triangles: the wall is thin (L/hs = 50), and evenly shaped cells
// through its thickness keep its bending response the same all along.
//
// Parameters (set from the case file's geometry.parameters): h, the cell size along the channel
// and across the fluid; n_wall, the number of cells across the wall.
DefineConstant[ h = {1e-3, Name "Parameters/h"} ];
DefineConstant[ n_wall = {2, Name "Parameters/n_wall"} ];

L = 0.05; R = 0.005; hs = 0.001;

Point(1) = {0, 0, 0};
Point(2) = {L, 0, 0};
Point(3) = {L, R, 0};
Point(4) = {0, R, 0};
Point(5) = {L, R + hs, 0};
Point(6) = {0, R + hs, 0};

Line(1) = {1, 2};  // axis
Line(2) = {2, 3};  // outlet
Line(3) = {4, 3};  // interface
Line(4) = {1, 4};  // inlet
Line(5) = {3, 5};  // clamp at the outlet end
Line(6) = {6, 5};  // outer wall
Line(7) = {4, 6};  // clamp at the inlet end

Curve Loop(1) = {1, 2, -3, -4};
Plane Surface(1) = {1};
Curve Loop(2) = {3, 5, -6, -7};
Plane Surface(2) = {2};

nx = Ceil(L / h);
ny = Ceil(R / h);
Transfinite Curve{1, 3, 6} = nx + 1;
Transfinite Curve{2, 4} = ny + 1;
Transfinite Curve{5, 7} = n_wall + 1;
Transfinite Surface{1};
Transfinite Surface{2};

Physical Surface("fluid", 1) = {1};
Physical Surface("solid", 2) = {2};
Physical Curve("inlet", 11) = {4};
Physical Curve("outlet", 12) = {2};
Physical Curve("axis", 13) = {1};
Physical Curve("interface", 14) = {3};
Physical Curve("clamp", 15) = {5, 7};
Physical Curve("outer_wall", 16) = {6};
