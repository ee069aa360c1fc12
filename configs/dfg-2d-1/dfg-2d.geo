// DFG "flow around a cylinder" (Schaefer & Turek 1996): the channel [0, 2.2] x [0, 0.41] minus the
// cylinder of diameter 0.1 centred at (0.2, 0.2). Used by dfg-2d-1 (Re 20) and dfg-2d-2 (Re 100).
//
// Graded for an explicit solver, whose step falls with the smallest cell (dt ~ h^2 / nu, h / |u|):
// size h on the cylinder, growing by `growth` per unit distance from it up to h_far, and at most
// h_wake in the box of the near wake (where the vortex street forms).
// Parameters (ONELAB "Parameters/<name>"; fluid.yaml mesh.size sets h):
DefineConstant[ h = {0.002, Name "Parameters/h"} ];
DefineConstant[ h_wake = {4 * h, Name "Parameters/h_wake"} ];
DefineConstant[ h_far = {12 * h, Name "Parameters/h_far"} ];
DefineConstant[ growth = {0.1, Name "Parameters/growth"} ];

L = 2.2; H = 0.41; xc = 0.2; yc = 0.2; r = 0.05;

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
// Pressure probes of the benchmark, (0.15, 0.2) and (0.25, 0.2), are the arc end points 8 and 6.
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

// Size: min(h + growth * distance to the cylinder, h_far), and h_wake in the near-wake box.
Field[1] = Distance;
Field[1].CurvesList = {5, 6, 7, 8};
Field[1].NumPointsPerCurve = 400;
Field[2] = MathEval;
Field[2].F = Sprintf("Min(%g, %g + %g * F1)", h_far, h, growth);
Field[3] = Box;
Field[3].VIn = h_wake;
Field[3].VOut = h_far;
Field[3].XMin = 0.1;
Field[3].XMax = 1.3;
Field[3].YMin = 0.06;
Field[3].YMax = 0.35;
Field[3].Thickness = 0.3;
Field[4] = Min;
Field[4].FieldsList = {2, 3};
Background Field = 4;
Mesh.MeshSizeExtendFromBoundary = 0;
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeFromCurvature = 0;
Mesh.Algorithm = 6;  // Frontal-Delaunay: well-shaped triangles
