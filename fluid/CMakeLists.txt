# fsi::fluid — the fluid solver library (src/), and the `fluid` executable (app/main.cpp) in build/bin/.
file(GLOB _src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
if(_src)
  add_library(fsi_fluid STATIC ${_src})
  target_include_directories(fsi_fluid PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(fsi_fluid PUBLIC fsi::common fsi::coupler)
  # Pressure solvers: CHOLMOD (sparse direct, rank 0) and hypre (BoomerAMG + PCG, distributed).
  target_link_libraries(fsi_fluid PUBLIC fsi_dep::suitesparse fsi_dep::hypre)
else()
  add_library(fsi_fluid INTERFACE)
  target_include_directories(fsi_fluid INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(fsi_fluid INTERFACE fsi::common fsi::coupler)
endif()
add_library(fsi::fluid ALIAS fsi_fluid)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/app/main.cpp)
  add_executable(fluid app/main.cpp)
  target_link_libraries(fluid PRIVATE fsi::fluid)
endif()
