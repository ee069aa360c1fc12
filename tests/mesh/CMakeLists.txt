# Mesh helpers, the Gmsh .msh reader, meshing .geo files through libgmsh, load_mesh.
fsi_add_gtest(NAME mesh_helpers SOURCES mesh_helpers_test.cpp LIBS fsi_common_mesh LABELS unit)
