# fsi::common — mesh, FE, config, the run (command line, run directory, timers, progress), I/O,
# partitioning, logging.
# Built as one static library per area (so an area under construction cannot break the others'
# builds), gathered into the umbrella target fsi::common that the rest of the project links.
# Public headers: common/include/fsi/common/*.hpp; sources: common/src/<area>/*.cpp.

set(FSI_COMMON_AREAS util config run mesh fe parallel io checkpoint)
set(_deps_util MPI::MPI_CXX Eigen3::Eigen)
set(_deps_config fsi_common_util yaml-cpp)
set(_deps_run fsi_common_util yaml-cpp)
set(_deps_mesh fsi_common_util fsi_common_fe fsi_dep::gmsh)
set(_deps_fe fsi_common_util)
set(_deps_parallel fsi_common_mesh fsi_dep::metis)
set(_deps_io fsi_common_parallel PkgConfig::HDF5_MPI)
set(_deps_checkpoint fsi_common_io fsi_common_config)

add_library(fsi_common INTERFACE)
add_library(fsi::common ALIAS fsi_common)
foreach(area IN LISTS FSI_COMMON_AREAS)
  file(GLOB _src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${area}/*.cpp)
  if(_src)
    add_library(fsi_common_${area} STATIC ${_src})
  else()
    add_library(fsi_common_${area} INTERFACE)
  endif()
  get_target_property(_type fsi_common_${area} TYPE)
  if(_type STREQUAL "INTERFACE_LIBRARY")
    target_include_directories(fsi_common_${area} INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
    target_link_libraries(fsi_common_${area} INTERFACE ${_deps_${area}})
  else()
    target_include_directories(fsi_common_${area} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
    target_link_libraries(fsi_common_${area} PUBLIC ${_deps_${area}})
  endif()
  target_link_libraries(fsi_common INTERFACE fsi_common_${area})
endforeach()
