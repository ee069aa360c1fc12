// Turek-Hron CSM flag (Turek & Hron 2006; docs/references.md) extruded into a 3D slab: the 2D
// flag of configs/turek-hron-csm1/flag.geo (the bar [0.2, 0.6] x [0.19, 0.21] minus the disc of
// the rigid cylinder, centre (0.2, 0.2), radius 0.05) swept over z in [0, t], t = one flag
// thickness (0.02 m) by default. With u_z = 0 on both z faces (solid.yaml) the slab is in plane
// strain, and its tip must move as the 2D flag's. The solid program meshes this file with
// quadratic tetrahedra (tet10) at size h.
DefineConstant[ h = {0.005, Name "Parameters/h"} ];
DefineConstant[ t = {0.02, Name "Parameters/t"} ];

cx = 0.2; cy = 0.2; radius = 0.05;
y_low = 0.19; y_high = 0.21; x_tip = 0.6;
x_root = cx + Sqrt(radius^2 - (cy - y_low)^2);  // where the bar's faces meet the arc

Point(1) = {cx, cy, 0, h};  // arc centre, not part of the solid
Point(2) = {x_root, y_low, 0, h};
Point(3) = {x_tip, y_low, 0, h};
Point(4) = {x_tip, cy, 0, h};
Point(5) = {x_tip, y_high, 0, h};
Point(6) = {x_root, y_high, 0, h};

Line(1) = {2, 3};        // lower face
Line(2) = {3, 4};        // free end, lower half
Line(3) = {4, 5};        // free end, upper half
Line(4) = {5, 6};        // upper face
Circle(5) = {6, 1, 2};   // clamped arc

Curve Loop(1) = {1, 2, 3, 4, 5};
Plane Surface(1) = {1};

// out[0] is the far z face, out[1] the volume, out[2..6] the faces swept from curves 1..5.
out[] = Extrude {0, 0, t} { Surface{1}; };

Physical Surface("clamped") = {out[6]};
Physical Surface("z_faces") = {1, out[0]};
Physical Surface("lower") = {out[2]};
Physical Surface("tip_end") = {out[3], out[4]};
Physical Surface("upper") = {out[5]};
Physical Volume("flag") = {out[1]};
