// The DFG channel [0, 2.2] x [0, 0.41] without the cylinder cut out: the cylinder of diameter 0.1
// centred at (0.2, 0.2) is immersed (the spring-body program holds it), so the fluid mesh covers
// it. Used by spring-cylinder-socket.
//
// Size h within `refined` of the cylinder's centre (the immersed body and its boundary layer),
// growing by `growth` per unit distance beyond it up to h_far.
// Parameters (ONELAB "Parameters/<name>"; fluid.yaml mesh.size sets h):
DefineConstant[ h = {0.01, Name "Parameters/h"} ];
DefineConstant[ h_far = {4 * h, Name "Parameters/h_far"} ];
DefineConstant[ growth = {0.2, Name "Parameters/growth"} ];
DefineConstant[ refined = {0.09, Name "Parameters/refined"} ];

L = 2.2; H = 0.41; xc = 0.2; yc = 0.2;

Point(1) = {0, 0, 0, h_far};
Point(2) = {L, 0, 0, h_far};
Point(3) = {L, H, 0, h_far};
Point(4) = {0, H, 0, h_far};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};

Physical Curve("inlet") = {4};
Physical Curve("outlet") = {2};
Physical Curve("walls") = {1, 3};
Physical Surface("fluid") = {1};

// Size: h within `refined` of the centre, then h + growth * (distance - refined), at most h_far.
Field[1] = MathEval;
Field[1].F = Sprintf("Min(%g, %g + %g * Max(0, Sqrt((x - %g)^2 + (y - %g)^2) - %g))", h_far, h,
                     growth, xc, yc, refined);
Background Field = 1;
Mesh.MeshSizeExtendFromBoundary = 0;
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeFromCurvature = 0;
Mesh.Algorithm = 6;  // Frontal-Delaunay: well-shaped triangles
