// Turek-Hron elastic flag (Oks et al. 2022, §3.1, Figure 3b): the rectangle [0.2, 0.6] x [0.19,
// 0.21] minus the cylinder disc (centre (0.2, 0.2), radius 0.05), so its left end is the cylinder
// arc, where it is clamped, and its free end is the segment x = 0.6 with point A = (0.6, 0.2) at
// its middle (a mesh node, so the tip displacement needs no interpolation). Meshed with quadratic
// triangles (tri6) by the solid program; size h. This file's own default is half the fluid's 5 mm
// near the flag (the 2:1 rule of Oks et al. 2022, §2.3.2, for the nodal coupling); the scene's
// solid.yaml sets 1.5x the fluid's for the quadrature-point coupling.
DefineConstant[ h = {0.0025, Name "Parameters/h"} ];

xc = 0.2; yc = 0.2; r = 0.05;
y0 = 0.19; y1 = 0.21; xt = 0.6;
xa = xc + Sqrt(r * r - (yc - y0) * (yc - y0));  // where the flag's edges meet the arc

Point(1) = {xc, yc, 0, h};   // arc centre (construction only)
Point(2) = {xa, y0, 0, h};
Point(3) = {xt, y0, 0, h};
Point(4) = {xt, yc, 0, h};   // point A
Point(5) = {xt, y1, 0, h};
Point(6) = {xa, y1, 0, h};

Line(1) = {2, 3};
Line(2) = {3, 4};
Line(3) = {4, 5};
Line(4) = {5, 6};
Circle(5) = {6, 1, 2};

Curve Loop(1) = {1, 2, 3, 4, 5};
Plane Surface(1) = {1};

Physical Curve("clamped") = {5};
Physical Curve("interface") = {1, 2, 3, 4};
Physical Point("A") = {4};
Physical Surface("flag") = {1};
