# Mesh helpers, the Gmsh .msh reader, meshing .geo files through libgmsh, load_mesh.
fsi_add_gtest(NAME mesh_helpers SOURCES mesh_helpers_test.cpp LIBS fsi_common_mesh LABELS unit)
fsi_add_gtest(NAME mesh_gmsh_reader SOURCES gmsh_reader_test.cpp LIBS fsi_common_mesh LABELS unit)
fsi_add_gtest(NAME mesh_gmsh_mesher SOURCES gmsh_mesher_test.cpp LIBS fsi_common_mesh LABELS unit)
fsi_add_mpi_gtest(NAME mesh_load_mpi SOURCES load_mesh_mpi_test.cpp LIBS fsi_common_mesh RANKS 1 2
                  LABELS mpi)
