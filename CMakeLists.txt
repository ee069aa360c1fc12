cmake_minimum_required(VERSION 3.25)
project(immersed_fsi VERSION 0.1.0 LANGUAGES C CXX)

# Immersed FSI for heart-valve simulation (after Oks et al. 2022).
# One CMake library per top-level folder; dependencies point one way:
#   common <- coupler <- {fluid, solid}
#   common <- postprocess <- {fluid, solid}
# fluid and solid never see each other.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)

option(FSI_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(FSI_WERROR "Treat warnings as errors" OFF)
option(FSI_BUILD_TESTS "Build the test suite" ON)

add_compile_options(-Wall -Wextra)
if(FSI_WERROR)
  add_compile_options(-Werror)
endif()
if(FSI_SANITIZE)
  # -O1 -g1: the sanitizers' useful floor, and line tables are all a report's stack needs. Against
  # RelWithDebInfo's -O2 -g this halves the compile time (coupler/src/fluid_coupling.cpp: 13.9 s
  # against 30.3 s) and the object sizes, which are most of the sanitizer pass's cost on 2 cores.
  set(CMAKE_C_FLAGS_RELWITHDEBINFO "-O1 -g1 -DNDEBUG")
  set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O1 -g1 -DNDEBUG")
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(FsiDependencies)

add_subdirectory(common)
add_subdirectory(postprocess)
add_subdirectory(coupler)
add_subdirectory(fluid)
add_subdirectory(solid)
# Launchers (fsirun, fsi-plot-tip) copied into build/bin beside the programs.
if(EXISTS ${PROJECT_SOURCE_DIR}/scripts/CMakeLists.txt)
  include(${PROJECT_SOURCE_DIR}/scripts/CMakeLists.txt)
endif()

if(FSI_BUILD_TESTS)
  enable_testing()
  include(FsiTesting)
  add_subdirectory(tests)
endif()
