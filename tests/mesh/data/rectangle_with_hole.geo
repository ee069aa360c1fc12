// Rectangle [0,2]x[0,1] with a circular hole of radius r at (0.5, 0.5), for the mesh tests:
// outer sides "inlet" (x = 0), "outlet" (x = 2), "walls" (y = 0 and y = 1), the circle "hole".
// Its clockwise outer loop makes Gmsh produce clockwise triangles, which the reader reorients.
DefineConstant[ h = {0.2, Name "Parameters/h"} ];
DefineConstant[ r = {0.2, Name "Parameters/r"} ];
Point(1) = {0, 0, 0, h};
Point(2) = {2, 0, 0, h};
Point(3) = {2, 1, 0, h};
Point(4) = {0, 1, 0, h};
Point(5) = {0.5, 0.5, 0, h};
Point(6) = {0.5 + r, 0.5, 0, h};
Point(7) = {0.5, 0.5 + r, 0, h};
Point(8) = {0.5 - r, 0.5, 0, h};
Point(9) = {0.5, 0.5 - r, 0, h};
Line(1) = {1, 4};
Line(2) = {4, 3};
Line(3) = {3, 2};
Line(4) = {2, 1};
Circle(5) = {6, 5, 7};
Circle(6) = {7, 5, 8};
Circle(7) = {8, 5, 9};
Circle(8) = {9, 5, 6};
Curve Loop(1) = {1, 2, 3, 4};
Curve Loop(2) = {5, 6, 7, 8};
Plane Surface(1) = {1, 2};
Physical Curve("inlet") = {1};
Physical Curve("outlet") = {3};
Physical Curve("walls") = {2, 4};
Physical Curve("hole") = {5, 6, 7, 8};
Physical Surface("fluid") = {1};
