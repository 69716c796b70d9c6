// A 2D section through two opposite leaflets of the native aortic root (the valve paper,
// seeds/000, §4.1.1 and Table 1), in metres, the flow along +x, symmetric about y = 0:
//  * the left ventricular outflow tract: a channel of half-width R_A, L_in long, ending at the
//    annulus x = 0;
//  * the sinus of Valsalva from the annulus to the sinotubular junction (x = L_s): the wall
//    starts behind the leaflet's root (at R_A + t_l), bulges out by b_s over the straight line
//    to R_S, and meets the ascending aorta of half-width R_S, L_ao long;
//  * two leaflets of length h_l and thickness t_l in the fully open position: their inner face
//    runs from the annulus (0, R_A) along the paper's truncated cone to half-width R_S, so that
//    the open valve leaves the orifice its annulus width; their root facet is the step of the
//    wall at the annulus (group annulus: the leaflets are clamped there). In a section the
//    leaflets coapt only if they are longer than the annulus half-width: Table 1's h_l = R_A
//    reaches the axis only straight and at right angles to it, and a leaflet bent by the
//    closing pressure falls short, so the section's default is h_l = 1.2 R_A (h_l is a key);
//  * the closing surface (paper §3.6): the segment across the orifice between the leaflets'
//    inner tip corners, embedded in the fluid, whose attached cells switch to solid at contact.
// Groups: inlet, outlet, wall, annulus, leaflet_1 (upper), leaflet_2 (lower), closing, fluid,
// solid. Sizes: h far from the leaflets, h_leaflet on them and on the closing segment.
SetFactory("Built-in");
DefineConstant[ R_A = {0.020, Name "Parameters/R_A"} ];
DefineConstant[ R_S = {0.022, Name "Parameters/R_S"} ];
DefineConstant[ h_l = {0.024, Name "Parameters/h_l"} ];
DefineConstant[ t_l = {0.001, Name "Parameters/t_l"} ];
DefineConstant[ L_in = {0.040, Name "Parameters/L_in"} ];
DefineConstant[ L_s = {0.032, Name "Parameters/L_s"} ];
DefineConstant[ b_s = {0.007, Name "Parameters/b_s"} ];
DefineConstant[ L_ao = {0.060, Name "Parameters/L_ao"} ];
DefineConstant[ h = {0.0015, Name "Parameters/h"} ];
DefineConstant[ h_leaflet = {0.0003, Name "Parameters/h_leaflet"} ];
DefineConstant[ h_valve = {0.0008, Name "Parameters/h_valve"} ];
DefineConstant[ n_sinus = {24, Name "Parameters/n_sinus"} ];

x_tip = Sqrt(h_l * h_l - (R_S - R_A) * (R_S - R_A));
If (x_tip >= L_s)
  Error("native_valve_2d.geo: the open leaflet (x_tip = %g) must end before the sinotubular junction L_s = %g", x_tip, L_s);
EndIf

// Upper half's wall and leaflet, then its mirror image; s = +1 upper, -1 lower.
For side In {0:1}
  s = 1 - 2 * side;
  p_in[side] = newp; Point(p_in[side]) = {-L_in, s * R_A, 0, h};
  p_root_in[side] = newp; Point(p_root_in[side]) = {0, s * R_A, 0, h_leaflet};
  p_root_out[side] = newp; Point(p_root_out[side]) = {0, s * (R_A + t_l), 0, h_leaflet};
  p_tip_in[side] = newp; Point(p_tip_in[side]) = {x_tip, s * R_S, 0, h_leaflet};
  p_tip_out[side] = newp; Point(p_tip_out[side]) = {x_tip, s * (R_S + t_l), 0, h_leaflet};
  // The sinus wall as a spline through n_sinus points of R_A + t_l + (R_S - R_A - t_l) x/L_s + b_s sin(pi x/L_s).
  sinus[] = {p_root_out[side]};
  For i In {1:n_sinus - 1}
    xi = L_s * i / n_sinus;
    yi = R_A + t_l + (R_S - R_A - t_l) * xi / L_s + b_s * Sin(Pi * xi / L_s);
    sinus[] += newp; Point(newp) = {xi, s * yi, 0, h};
  EndFor
  p_stj[side] = newp; Point(p_stj[side]) = {L_s, s * R_S, 0, h};
  sinus[] += p_stj[side];
  p_out[side] = newp; Point(p_out[side]) = {L_s + L_ao, s * R_S, 0, h};

  l_lvot[side] = newl; Line(l_lvot[side]) = {p_in[side], p_root_in[side]};
  l_root[side] = newl; Line(l_root[side]) = {p_root_in[side], p_root_out[side]};
  l_sinus[side] = newl; Spline(l_sinus[side]) = sinus[];
  l_aorta[side] = newl; Line(l_aorta[side]) = {p_stj[side], p_out[side]};
  l_inner[side] = newl; Line(l_inner[side]) = {p_root_in[side], p_tip_in[side]};
  l_tip[side] = newl; Line(l_tip[side]) = {p_tip_in[side], p_tip_out[side]};
  l_outer[side] = newl; Line(l_outer[side]) = {p_tip_out[side], p_root_out[side]};
  loop = newll; Curve Loop(loop) = {l_root[side], -l_outer[side], -l_tip[side], -l_inner[side]};
  leaflet[side] = news; Plane Surface(leaflet[side]) = {loop};
EndFor

l_inlet = newl; Line(l_inlet) = {p_in[1], p_in[0]};
l_outlet = newl; Line(l_outlet) = {p_out[0], p_out[1]};
l_closing = newl; Line(l_closing) = {p_tip_in[1], p_tip_in[0]};

// The fluid: the channel minus the leaflets, one loop around the outside (ventricle, lower
// wall, lower sinus around the lower leaflet, aorta, outlet, and back along the top).
outer = newll;
Curve Loop(outer) = {l_inlet, l_lvot[0], l_inner[0], l_tip[0], l_outer[0], l_sinus[0], l_aorta[0], l_outlet,
                     -l_aorta[1], -l_sinus[1], -l_outer[1], -l_tip[1], -l_inner[1], -l_lvot[1]};
fluid = news; Plane Surface(fluid) = {outer};
Curve{l_closing} In Surface{fluid};

Physical Surface("fluid", 1) = {fluid};
Physical Surface("solid", 2) = {leaflet[0], leaflet[1]};
Physical Curve("inlet", 11) = {l_inlet};
Physical Curve("outlet", 12) = {l_outlet};
Physical Curve("wall", 13) = {l_lvot[0], l_lvot[1], l_sinus[0], l_sinus[1], l_aorta[0], l_aorta[1]};
Physical Curve("annulus", 14) = {l_root[0], l_root[1]};
Physical Curve("leaflet_1", 15) = {l_inner[0], l_tip[0], l_outer[0]};
Physical Curve("leaflet_2", 16) = {l_inner[1], l_tip[1], l_outer[1]};
Physical Curve("closing", 17) = {l_closing};

// Cell size: h_leaflet on the leaflets, h_valve over the region they sweep (the orifice and
// the sinus, where the mesh follows them: cells of one size there degrade evenly rather than
// a fine band trailing each tip), growing to h upstream and downstream.
Field[1] = Distance;
Field[1].CurvesList = {l_inner[], l_tip[], l_outer[]};
Field[1].NumPointsPerCurve = 200;
Field[2] = Threshold;
Field[2].InField = 1;
Field[2].SizeMin = h_leaflet;
Field[2].SizeMax = h;
Field[2].DistMin = 0.0003;
Field[2].DistMax = 0.002;
Field[3] = Box;
Field[3].VIn = h_valve;
Field[3].VOut = h;
Field[3].XMin = -0.25 * L_in; Field[3].XMax = L_s + 0.005;
Field[3].YMin = -R_S - b_s - t_l; Field[3].YMax = R_S + b_s + t_l;
Field[3].Thickness = 0.01;
Field[4] = Min;
Field[4].FieldsList = {2, 3};
Background Field = 4;
Mesh.MeshSizeExtendFromBoundary = 0;
Mesh.MeshSizeFromPoints = 0;
Mesh.Algorithm = 6;
