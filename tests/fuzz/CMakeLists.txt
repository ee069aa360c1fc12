# Fuzz targets for the config loader and the Gmsh reader (see cmake/FsiFuzz.cmake and
# bench/fuzz/run). Nothing is built here unless FSI_FUZZ=ON; the seed corpus lives in corpus/.
option(FSI_FUZZ "Build the libFuzzer targets of tests/fuzz (clang++ only)" OFF)
if(FSI_FUZZ)
  include(FsiFuzz)
  # The fluid config reader and the two files it calls, rather than the whole fsi_fluid_solver:
  # Debian's clang 14 cannot compile fluid/src/fluid_quantities.cpp (a lambda capturing a
  # structured binding, C++20 but only in clang >= 16), and the reader needs nothing else.
  add_library(fsi_fuzz_fluid_config STATIC ${PROJECT_SOURCE_DIR}/fluid/src/fluid_config.cpp
                                           ${PROJECT_SOURCE_DIR}/fluid/src/time_function.cpp
                                           ${PROJECT_SOURCE_DIR}/fluid/src/butcher_tableau.cpp)
  target_include_directories(fsi_fuzz_fluid_config PUBLIC ${PROJECT_SOURCE_DIR}/fluid/include)
  target_link_libraries(fsi_fuzz_fluid_config PUBLIC fsi::common)
  fsi_add_fuzzer(NAME fuzz_config SOURCES fuzz_config.cpp LIBS fsi_fuzz_fluid_config fsi::solid)
  fsi_add_fuzzer(NAME fuzz_gmsh SOURCES fuzz_gmsh.cpp LIBS fsi_common_mesh)
endif()
