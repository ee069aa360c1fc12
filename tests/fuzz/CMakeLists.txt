# Fuzz targets for the config loader and the Gmsh reader. With FSI_FUZZ=ON (clang++, see
# cmake/FsiFuzz.cmake and bench/fuzz/run) they are libFuzzer executables; in every other build
# they are linked with mutation_replay.cpp instead and run as tests for a bounded time from the
# corpus in corpus/ (FSI_FUZZ_SECONDS each, 10 by default; the sanitizer pass sets more).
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
else()
  set(FSI_FUZZ_SECONDS 10 CACHE STRING "Seconds each fuzz target's replay test mutates its corpus")
  foreach(_target IN ITEMS config gmsh)
    add_executable(fuzz_${_target}_replay fuzz_${_target}.cpp mutation_replay.cpp)
    set_target_properties(fuzz_${_target}_replay PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                                                          ${PROJECT_BINARY_DIR}/tests)
    # A fixed seed per target: a failure repeats with the same inputs.
    add_test(NAME fuzz_replay.${_target}
             COMMAND fuzz_${_target}_replay ${FSI_FUZZ_SECONDS} 20261219
                     ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${_target}
             WORKING_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
    set_tests_properties(fuzz_replay.${_target} PROPERTIES LABELS "unit;badinput"
                         TIMEOUT 600 PASS_REGULAR_EXPRESSION "no crash")
  endforeach()
  target_link_libraries(fuzz_config_replay PRIVATE fsi::fluid fsi::solid)
  target_link_libraries(fuzz_gmsh_replay PRIVATE fsi_common_mesh)
endif()
