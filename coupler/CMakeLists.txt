# fsi::coupler — transports (MPMD intercommunicator, MPI port, TCP socket), handshake and protocol,
# point location, transfer operators J and S = Jᵀ. Linked by both programs (and by third-party solids).
# It reads the `coupling.transport` block both programs share (config) and holds both programs'
# main() error path (the run guard's clean stop, in checkpoint), so it links all of common.
set(_coupler_common fsi::common)
file(GLOB_RECURSE _src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
if(_src)
  add_library(fsi_coupler STATIC ${_src})
  target_include_directories(fsi_coupler PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(fsi_coupler PUBLIC ${_coupler_common})
  # The watchdog guarding MPI_Comm_accept/connect is a thread.
  find_package(Threads REQUIRED)
  target_link_libraries(fsi_coupler PRIVATE Threads::Threads)
else()
  add_library(fsi_coupler INTERFACE)
  target_include_directories(fsi_coupler INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(fsi_coupler INTERFACE ${_coupler_common})
endif()
add_library(fsi::coupler ALIAS fsi_coupler)

add_subdirectory(tools)
