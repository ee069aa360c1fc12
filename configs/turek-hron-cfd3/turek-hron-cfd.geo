// Turek & Hron (2006) CFD benchmarks: the channel [0, 2.5] x [0, 0.41] minus the cylinder (centre
// (0.2, 0.2), radius 0.05) and the rigid flag [0.2, 0.6] x [0.19, 0.21] attached to it, both cut
// out of the fluid. Used by turek-hron-cfd2 (Re 100, steady) and turek-hron-cfd3 (Re 200).
//
// Graded for an explicit solver: size h on the cylinder and the flag, growing by `growth` per unit
// distance up to h_far, and at most h_wake in the box of the near wake.
// Parameters (ONELAB "Parameters/<name>"; fluid.yaml mesh.size sets h):
SetFactory("OpenCASCADE");
DefineConstant[ h = {0.002, Name "Parameters/h"} ];
// The near wake at 2 h: the flag's lift amplitude in CFD3 at h = 2 mm is +4.8 % with the wake at
// 4 h, +3.6 % at 3 h and +1.5 % at 2 h (docs/validation.md, section "Turek-Hron CFD3").
DefineConstant[ h_wake = {2 * h, Name "Parameters/h_wake"} ];
DefineConstant[ h_far = {12 * h, Name "Parameters/h_far"} ];
DefineConstant[ growth = {0.1, Name "Parameters/growth"} ];

L = 2.5; H = 0.41; xc = 0.2; yc = 0.2; r = 0.05;
Rectangle(1) = {0, 0, 0, L, H};
Disk(2) = {xc, yc, 0, r};
Rectangle(3) = {xc, 0.19, 0, 0.4, 0.02};
BooleanDifference(10) = { Surface{1}; Delete; }{ Surface{2, 3}; Delete; };

e = 1e-6;
inlet() = Curve In BoundingBox{-e, -e, -e, e, H + e, e};
outlet() = Curve In BoundingBox{L - e, -e, -e, L + e, H + e, e};
bottom() = Curve In BoundingBox{-e, -e, -e, L + e, e, e};
top() = Curve In BoundingBox{-e, H - e, -e, L + e, H + e, e};
cylinder() = Curve In BoundingBox{xc - r - e, yc - r - e, -e, xc + r + e, yc + r + e, e};
flag() = Curve In BoundingBox{xc + 0.04, 0.19 - e, -e, 0.6 + e, 0.21 + e, e};
Physical Curve("inlet") = inlet();
Physical Curve("outlet") = outlet();
Physical Curve("walls") = {bottom(), top()};
Physical Curve("cylinder") = cylinder();
Physical Curve("flag") = flag();
Physical Surface("fluid") = {10};

Field[1] = Distance;
Field[1].CurvesList = {cylinder(), flag()};
Field[1].NumPointsPerCurve = 400;
Field[2] = MathEval;
Field[2].F = Sprintf("Min(%g, %g + %g * F1)", h_far, h, growth);
Field[3] = Box;
Field[3].VIn = h_wake;
Field[3].VOut = h_far;
Field[3].XMin = 0.1;
Field[3].XMax = 1.5;
Field[3].YMin = 0.04;
Field[3].YMax = 0.37;
Field[3].Thickness = 0.3;
Field[4] = Min;
Field[4].FieldsList = {2, 3};
Background Field = 4;
Mesh.MeshSizeExtendFromBoundary = 0;
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeFromCurvature = 0;
Mesh.Algorithm = 6;  // Frontal-Delaunay
