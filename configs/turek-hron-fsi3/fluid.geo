// Turek-Hron FSI channel, fluid side of the immersed method (Oks et al. 2022, §3.1, Figure 3). The
// channel [0, 2.5] x [0, 0.41] minus the rigid cylinder (centre (0.2, 0.2), radius 0.05): the
// cylinder is cut out, the elastic flag is NOT - the fluid mesh covers it (immersed, Oks et al.
// 2022, §2.3). Graded: size h in the box the flag sweeps (plus a margin for its boundary layers
// and the near wake), growing linearly over `grade` to h_far elsewhere.
//
// Parameters: h is fluid.yaml's mesh.size, the others are set by name in its mesh.parameters
// (e.g. fsirun turek-hron-fsi3 --set fluid.mesh.parameters.h_far=0.01):
DefineConstant[ h = {0.005, Name "Parameters/h"} ];
DefineConstant[ h_far = {4 * h, Name "Parameters/h_far"} ];
DefineConstant[ box_x0 = {0.12, Name "Parameters/box_x0"} ];
DefineConstant[ box_x1 = {0.72, Name "Parameters/box_x1"} ];
DefineConstant[ box_y0 = {0.13, Name "Parameters/box_y0"} ];
DefineConstant[ box_y1 = {0.27, Name "Parameters/box_y1"} ];
DefineConstant[ grade = {0.15, Name "Parameters/grade"} ];

L = 2.5; H = 0.41; xc = 0.2; yc = 0.2; r = 0.05;

Point(1) = {0, 0, 0, h_far};
Point(2) = {L, 0, 0, h_far};
Point(3) = {L, H, 0, h_far};
Point(4) = {0, H, 0, h_far};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 1};

Point(5) = {xc, yc, 0, h};
Point(6) = {xc + r, yc, 0, h};
Point(7) = {xc, yc + r, 0, h};
Point(8) = {xc - r, yc, 0, h};
Point(9) = {xc, yc - r, 0, h};
Circle(5) = {6, 5, 7};
Circle(6) = {7, 5, 8};
Circle(7) = {8, 5, 9};
Circle(8) = {9, 5, 6};

Curve Loop(1) = {1, 2, 3, 4};
Curve Loop(2) = {5, 6, 7, 8};
Plane Surface(1) = {1, 2};

Physical Curve("inlet") = {4};
Physical Curve("outlet") = {2};
Physical Curve("walls") = {1, 3};
Physical Curve("cylinder") = {5, 6, 7, 8};
Physical Surface("fluid") = {1};

// Size field: h inside the box, h_far at distance >= grade from it, linear in between.
Field[1] = Box;
Field[1].VIn = h;
Field[1].VOut = h_far;
Field[1].XMin = box_x0;
Field[1].XMax = box_x1;
Field[1].YMin = box_y0;
Field[1].YMax = box_y1;
Field[1].Thickness = grade;
Background Field = 1;
Mesh.MeshSizeExtendFromBoundary = 0;
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeFromCurvature = 0;
