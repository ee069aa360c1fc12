// fsi-tiny as a 3D slab, solid side: the Turek-Hron FSI3 flag of configs/turek-hron-fsi3/solid.geo
// (the rectangle [0.2, 0.6] x [0.19, 0.21] minus the disc of the rigid cylinder, centre (0.2,
// 0.2), radius 0.05) swept over z in [0, t], the fluid slab's thickness, so that the flag spans the
// channel from one z face to the other as the 2D flag does. In `layers` structured layers, each
// extruded quadratic-triangle prism cut into quadratic tetrahedra (tet10, meshed by the solid
// program at size h). With u_z = 0 on both z faces (solid.yaml) the slab is in plane strain, the
// 2D flag's state. The tip A = (0.6, 0.2, t/2) lies on the free end's mid-line.
DefineConstant[ h = {0.01, Name "Parameters/h"} ];
DefineConstant[ t = {0.04, Name "Parameters/t"} ];
DefineConstant[ layers = {2, Name "Parameters/layers"} ];

xc = 0.2; yc = 0.2; r = 0.05;
y0 = 0.19; y1 = 0.21; xt = 0.6;
xa = xc + Sqrt(r * r - (yc - y0) * (yc - y0));  // where the flag's edges meet the arc

Point(1) = {xc, yc, 0, h};   // arc centre (construction only)
Point(2) = {xa, y0, 0, h};
Point(3) = {xt, y0, 0, h};
Point(4) = {xt, yc, 0, h};   // A's line, swept in z
Point(5) = {xt, y1, 0, h};
Point(6) = {xa, y1, 0, h};

Line(1) = {2, 3};
Line(2) = {3, 4};
Line(3) = {4, 5};
Line(4) = {5, 6};
Circle(5) = {6, 1, 2};

Curve Loop(1) = {1, 2, 3, 4, 5};
Plane Surface(1) = {1};

// out[0] is the far z face, out[1] the volume, out[2..6] the faces swept from curves 1..5.
out[] = Extrude {0, 0, t} { Surface{1}; Layers{layers}; };

Physical Surface("clamped") = {out[6]};
Physical Surface("interface") = {out[2], out[3], out[4], out[5]};
Physical Surface("z_faces") = {1, out[0]};
Physical Volume("flag") = {out[1]};
