// A leaflet-like plate for the 3D solid's speed runs (docs/performance.md): a 10 mm x 10 mm sheet
// of thickness t, clamped along one edge (the leaflet's attachment to the frame) and loaded by a
// follower pressure on one face (a transvalvular pressure). Meshed by the solid program with
// quadratic tetrahedra (tet10): triangles of size h in the plane, extruded in `layers` layers
// through the thickness (each prism cut into 3 tetrahedra). h = 0.24 mm with 2 layers gives 24,804
// cells and 42,185 nodes, the solid size of Oks et al. 2022 (§2.4: 25 x 10^3 solid elements).
DefineConstant[ h = {0.00024, Name "Parameters/h"} ];
DefineConstant[ t = {0.0004, Name "Parameters/t"} ];
DefineConstant[ layers = {2, Name "Parameters/layers"} ];

a = 0.01;  // side
Point(1) = {0, 0, 0, h};
Point(2) = {a, 0, 0, h};
Point(3) = {a, a, 0, h};
Point(4) = {0, a, 0, h};
Line(1) = {1, 2};  // y = 0
Line(2) = {2, 3};  // x = a: the free edge
Line(3) = {3, 4};  // y = a
Line(4) = {4, 1};  // x = 0: attached
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};

out[] = Extrude {0, 0, t} { Surface{1}; Layers{layers}; };
// out[0]: the top face (z = t), out[1]: the volume, out[2..5]: the sides from lines 1..4.
Physical Surface("loaded") = {1};
Physical Surface("top") = {out[0]};
Physical Surface("attached") = {out[5]};
Physical Surface("free_edge") = {out[3]};
Physical Surface("sides") = {out[2], out[4]};
Physical Volume("leaflet") = {out[1]};
