// A straight square channel [0, 1.5] x [0, 0.41] x [0, 0.41] (the cross-section of the DFG 3D
// benchmarks) for speed measurements of the 3D solver: unstructured tetrahedra of uniform size h.
// Default h = 0.0125 gives about 1e5 nodes.
SetFactory("OpenCASCADE");
DefineConstant[ h = {0.0125, Name "Parameters/h"} ];
L = 1.5; H = 0.41;
Box(1) = {0, 0, 0, L, H, H};
e = 1e-6;
Physical Surface("inlet") = Surface In BoundingBox{-e, -e, -e, e, H + e, H + e};
Physical Surface("outlet") = Surface In BoundingBox{L - e, -e, -e, L + e, H + e, H + e};
walls() = Surface In BoundingBox{-e, -e, -e, L + e, e, H + e};
walls() += Surface In BoundingBox{-e, H - e, -e, L + e, H + e, H + e};
walls() += Surface In BoundingBox{-e, -e, -e, L + e, H + e, e};
walls() += Surface In BoundingBox{-e, -e, H - e, L + e, H + e, H + e};
Physical Surface("walls") = walls();
Physical Volume("fluid") = {1};
Mesh.MeshSizeMin = h;
Mesh.MeshSizeMax = h;
Mesh.Algorithm3D = 10;  // HXT: fast, deterministic with one thread
