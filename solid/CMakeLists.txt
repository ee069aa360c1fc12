# fsi::solid — the solid solver library (src/), and the `solid` executable (app/main.cpp) in build/bin/.
# SuiteSparse (CHOLMOD, UMFPACK) backs the sparse direct solves of the Newton systems; it stays
# private to the library (only src/linear_solver.cpp includes it). Its periodic statistics are
# fsi::postprocess's.
file(GLOB _src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
if(_src)
  add_library(fsi_solid STATIC ${_src})
  target_include_directories(fsi_solid PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(fsi_solid PUBLIC fsi::common fsi::coupler fsi::postprocess
                                  PRIVATE fsi_dep::suitesparse)
else()
  add_library(fsi_solid INTERFACE)
  target_include_directories(fsi_solid INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(fsi_solid INTERFACE fsi::common fsi::coupler)
endif()
add_library(fsi::solid ALIAS fsi_solid)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/app/main.cpp)
  add_executable(solid app/main.cpp)
  target_link_libraries(solid PRIVATE fsi::solid)
  # Its keys go into docs/config.md (tests/config: update_config_reference, config_reference_uptodate).
  set_property(GLOBAL APPEND PROPERTY FSI_CONFIG_REFERENCE_PROGRAMS solid)
endif()
