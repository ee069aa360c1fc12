// Turek-Hron CSM flag (Turek & Hron 2006; docs/references.md): the elastic bar [0.2, 0.6] x [0.19,
// 0.21] minus the disc of the rigid cylinder (centre (0.2, 0.2), radius 0.05). Its left end is the
// arc where it is clamped to the cylinder; point A = (0.6, 0.2), the middle of its free end, is a
// mesh node. The solid program meshes this file with quadratic triangles (tri6) at size h.
DefineConstant[ h = {0.005, Name "Parameters/h"} ];

cx = 0.2; cy = 0.2; radius = 0.05;
y_low = 0.19; y_high = 0.21; x_tip = 0.6;
x_root = cx + Sqrt(radius^2 - (cy - y_low)^2);  // where the bar's faces meet the arc

Point(1) = {cx, cy, 0, h};  // arc centre, not part of the solid
Point(2) = {x_root, y_low, 0, h};
Point(3) = {x_tip, y_low, 0, h};
Point(4) = {x_tip, cy, 0, h};  // A
Point(5) = {x_tip, y_high, 0, h};
Point(6) = {x_root, y_high, 0, h};

Line(1) = {2, 3};        // lower face
Line(2) = {3, 4};        // free end, lower half
Line(3) = {4, 5};        // free end, upper half
Line(4) = {5, 6};        // upper face
Circle(5) = {6, 1, 2};   // clamped arc

Curve Loop(1) = {1, 2, 3, 4, 5};
Plane Surface(1) = {1};

Physical Curve("clamped") = {5};
Physical Curve("lower") = {1};
Physical Curve("tip_end") = {2, 3};
Physical Curve("upper") = {4};
Physical Point("A") = {4};
Physical Surface("flag") = {1};
