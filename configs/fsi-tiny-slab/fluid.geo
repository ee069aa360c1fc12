// fsi-tiny as a 3D slab, fluid side: the Turek-Hron FSI channel of configs/turek-hron-fsi3/fluid.geo
// (the channel [0, 2.5] x [0, 0.41] minus the rigid cylinder, centre (0.2, 0.2), radius 0.05; the
// flag is not cut out: the fluid mesh covers it, Oks et al. 2022, §2.3) with the same graded size
// field, extruded over z in [0, t] in `layers` structured layers of tetrahedra (each extruded
// prism cut into three). The cross-section is meshed exactly as the 2D scene's, so the slab differs
// from the 2D run only by the third dimension. Both z faces are tagged `z_faces`; fluid.yaml makes
// them slip walls (u.n = 0, free tangential traction), so that a flow independent of z is a
// solution and the slab must reproduce the 2D flow.
//
// Parameters: h is fluid.yaml's mesh.size; t and layers by name in mesh.parameters. The default
// t = 2 h at the default h = 0.02 m is two cells of the flag's box.
DefineConstant[ h = {0.02, Name "Parameters/h"} ];
DefineConstant[ h_far = {4 * h, Name "Parameters/h_far"} ];
DefineConstant[ t = {0.04, Name "Parameters/t"} ];
DefineConstant[ layers = {2, Name "Parameters/layers"} ];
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

// The size field of the 2D scene, evaluated on the z = 0 cross-section (the extrusion copies it).
Field[1] = Box;
Field[1].VIn = h;
Field[1].VOut = h_far;
Field[1].XMin = box_x0;
Field[1].XMax = box_x1;
Field[1].YMin = box_y0;
Field[1].YMax = box_y1;
Field[1].ZMin = -1;
Field[1].ZMax = 1;
Field[1].Thickness = grade;
Background Field = 1;
Mesh.MeshSizeExtendFromBoundary = 0;
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeFromCurvature = 0;

// out[0] is the far z face, out[1] the volume, out[2..9] the faces swept from curves 1..8.
out[] = Extrude {0, 0, t} { Surface{1}; Layers{layers}; };

Physical Surface("inlet") = {out[5]};
Physical Surface("outlet") = {out[3]};
Physical Surface("walls") = {out[2], out[4]};
Physical Surface("cylinder") = {out[6], out[7], out[8], out[9]};
Physical Surface("z_faces") = {1, out[0]};
Physical Volume("fluid") = {out[1]};
