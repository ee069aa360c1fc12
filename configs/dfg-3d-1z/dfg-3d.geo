// DFG 3D "flow around a cylinder", case 3D-1Z (Schaefer & Turek 1996): the square channel
// [0, 2.5] x [0, 0.41] x [0, 0.41] minus the cylinder of diameter 0.1 whose axis is parallel to z
// through (x, y) = (0.5, 0.2) and spans the whole channel height.
//
// Built as the 2D section (channel minus circle) extruded along z in two halves, so that the
// benchmark's pressure points (0.45, 0.2, 0.205) and (0.55, 0.2, 0.205) are geometry points and
// therefore mesh nodes (the pressure difference is then read at nodes, not interpolated).
//
// Graded for an explicit solver, whose step falls with the smallest cell: size h on the cylinder,
// growing by `growth` per unit distance from it up to h_far, and at most h_wake in the box of the
// near wake. Parameters (ONELAB "Parameters/<name>"; fluid.yaml mesh.size sets h, the others are
// set by name in mesh.parameters, e.g. --set mesh.parameters.h_far=0.03):
DefineConstant[ h = {0.007, Name "Parameters/h"} ];
DefineConstant[ h_wake = {2 * h, Name "Parameters/h_wake"} ];
DefineConstant[ h_far = {4 * h, Name "Parameters/h_far"} ];
DefineConstant[ growth = {0.2, Name "Parameters/growth"} ];

L = 2.5; H = 0.41; xc = 0.5; yc = 0.2; r = 0.05;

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
// The arc end points 8 and 6 are (0.45, 0.2) and (0.55, 0.2): extruded, they give the z-lines on
// which the pressure points lie, and the point at z = H/2 where the two halves meet.
Circle(5) = {6, 5, 7};
Circle(6) = {7, 5, 8};
Circle(7) = {8, 5, 9};
Circle(8) = {9, 5, 6};

Curve Loop(1) = {1, 2, 3, 4};
Curve Loop(2) = {5, 6, 7, 8};
Plane Surface(1) = {1, 2};

lower[] = Extrude {0, 0, H / 2} { Surface{1}; };
upper[] = Extrude {0, 0, H / 2} { Surface{lower[0]}; };
Coherence;

e = 1e-6;
Physical Surface("inlet") = Surface In BoundingBox{-e, -e, -e, e, H + e, H + e};
Physical Surface("outlet") = Surface In BoundingBox{L - e, -e, -e, L + e, H + e, H + e};
walls[] = Surface In BoundingBox{-e, -e, -e, L + e, e, H + e};
walls[] += Surface In BoundingBox{-e, H - e, -e, L + e, H + e, H + e};
walls[] += Surface In BoundingBox{-e, -e, -e, L + e, H + e, e};
walls[] += Surface In BoundingBox{-e, -e, H - e, L + e, H + e, H + e};
Physical Surface("walls") = walls[];
cylinder[] = Surface In BoundingBox{xc - r - e, yc - r - e, -e, xc + r + e, yc + r + e, H + e};
Physical Surface("cylinder") = cylinder[];
Physical Volume("fluid") = {lower[1], upper[1]};

// Size: min(h + growth * distance to the cylinder, h_far), and h_wake in the near-wake box. The
// distance to the cylinder is analytic (distance to the axis minus r): no sampled Distance field.
Field[2] = MathEval;
Field[2].F = Sprintf("Min(%g, %g + %g * Max(0, Sqrt((x - %g)^2 + (y - %g)^2) - %g))", h_far, h,
                     growth, xc, yc, r);
Field[3] = Box;
Field[3].VIn = h_wake;
Field[3].VOut = h_far;
Field[3].XMin = 0.4;
Field[3].XMax = 1.0;
Field[3].YMin = 0.1;
Field[3].YMax = 0.3;
Field[3].ZMin = 0;
Field[3].ZMax = H;
Field[3].Thickness = 0.1;
Field[4] = Min;
Field[4].FieldsList = {2, 3};
Background Field = 4;
Mesh.MeshSizeExtendFromBoundary = 0;
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeFromCurvature = 0;
Mesh.Algorithm = 6;  // Frontal-Delaunay surfaces
