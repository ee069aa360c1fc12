# Coupler tools: the fake programs used by the program-level coupling tests (their fluid meshes:
# common's box_mesh.hpp), a solid without MPI that speaks the TCP protocol from
# docs/coupling-protocol.md alone, the coupling benchmark and a mesh mirror.
foreach(program fakefluid fakesolid solid-prescribed coupling-bench)
  string(REPLACE "-" "_" source ${program})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${source}.cpp)
    add_executable(${program} ${source}.cpp program_support.cpp)
    target_link_libraries(${program} PRIVATE fsi::coupler)
  endif()
endforeach()

# The exact mirror image of a 2D .msh (the mirror-symmetry test, bench/fsi/mirror.sh): plain C++.
add_executable(mirror-msh mirror_msh.cpp)

# Written against the protocol document only: no MPI, no fsi library.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/nompi_solid.cpp)
  add_executable(nompi-solid nompi_solid.cpp)
endif()
add_executable(spring-body spring_body.cpp)  # the worked example of the protocol document
