# Every dependency comes from Debian 12; each is wrapped in an imported target named fsi_dep::<name>
# so that the rest of the build never spells include paths or library names.

find_package(MPI REQUIRED COMPONENTS C CXX)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(PkgConfig REQUIRED)

# HDF5: the Open MPI parallel build (libhdf5-openmpi-dev), needed for collective writes.
pkg_check_modules(HDF5_MPI REQUIRED IMPORTED_TARGET hdf5-openmpi)

# METIS ships no CMake or pkg-config file in Debian.
find_path(METIS_INCLUDE_DIR metis.h REQUIRED)
find_library(METIS_LIBRARY metis REQUIRED)
add_library(fsi_dep_metis INTERFACE)
target_include_directories(fsi_dep_metis SYSTEM INTERFACE ${METIS_INCLUDE_DIR})
target_link_libraries(fsi_dep_metis INTERFACE ${METIS_LIBRARY})
add_library(fsi_dep::metis ALIAS fsi_dep_metis)

# Gmsh (libgmsh-dev): geometry (.geo) to mesh at run time.
find_path(GMSH_INCLUDE_DIR gmsh.h REQUIRED)
find_library(GMSH_LIBRARY gmsh REQUIRED)
add_library(fsi_dep_gmsh INTERFACE)
target_include_directories(fsi_dep_gmsh SYSTEM INTERFACE ${GMSH_INCLUDE_DIR})
target_link_libraries(fsi_dep_gmsh INTERFACE ${GMSH_LIBRARY})
add_library(fsi_dep::gmsh ALIAS fsi_dep_gmsh)

# hypre (libhypre-dev): BoomerAMG-preconditioned CG for the pressure Laplacian.
find_path(HYPRE_INCLUDE_DIR HYPRE.h PATH_SUFFIXES hypre REQUIRED)
find_library(HYPRE_LIBRARY HYPRE REQUIRED)
add_library(fsi_dep_hypre INTERFACE)
target_include_directories(fsi_dep_hypre SYSTEM INTERFACE ${HYPRE_INCLUDE_DIR})
target_link_libraries(fsi_dep_hypre INTERFACE ${HYPRE_LIBRARY} MPI::MPI_C)
add_library(fsi_dep::hypre ALIAS fsi_dep_hypre)

# SuiteSparse CHOLMOD (libsuitesparse-dev): sparse Cholesky of the pressure Laplacian, factored once.
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
find_library(UMFPACK_LIBRARY umfpack REQUIRED)
find_library(SUITESPARSE_CONFIG_LIBRARY suitesparseconfig REQUIRED)
add_library(fsi_dep_suitesparse INTERFACE)
target_include_directories(fsi_dep_suitesparse SYSTEM INTERFACE ${CHOLMOD_INCLUDE_DIR})
target_link_libraries(fsi_dep_suitesparse INTERFACE ${CHOLMOD_LIBRARY} ${UMFPACK_LIBRARY}
                                                    ${SUITESPARSE_CONFIG_LIBRARY})
add_library(fsi_dep::suitesparse ALIAS fsi_dep_suitesparse)
