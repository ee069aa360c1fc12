# fsi::coupler — transports (MPMD intercommunicator, MPI port, TCP socket), handshake and protocol,
# point location, transfer operators J and S = Jᵀ. Linked by both programs (and by third-party solids).
file(GLOB _src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
if(_src)
  add_library(fsi_coupler STATIC ${_src})
  target_include_directories(fsi_coupler PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(fsi_coupler PUBLIC fsi::common)
else()
  add_library(fsi_coupler INTERFACE)
  target_include_directories(fsi_coupler INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(fsi_coupler INTERFACE fsi::common)
endif()
add_library(fsi::coupler ALIAS fsi_coupler)
