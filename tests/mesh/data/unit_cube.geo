// Unit cube [0,1]^3 for the mesh tests: faces tagged by the axis they face (xmin ... zmax), one
// region, a named corner point. Mesh size: parameter h.
DefineConstant[ h = {0.5, Name "Parameters/h"} ];
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 1, 1, 1};
MeshSize{ PointsOf{ Volume{1}; } } = h;
// OpenCASCADE numbers the box faces xmin, xmax, ymin, ymax, zmin, zmax.
Physical Surface("xmin") = {1};
Physical Surface("xmax") = {2};
Physical Surface("ymin") = {3};
Physical Surface("ymax") = {4};
Physical Surface("zmin") = {5};
Physical Surface("zmax") = {6};
Physical Volume("solid") = {1};
Physical Point("origin") = Point In BoundingBox{-1e-6, -1e-6, -1e-6, 1e-6, 1e-6, 1e-6};
