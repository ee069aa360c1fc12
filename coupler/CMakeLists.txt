# fsi::coupler — transports (MPMD intercommunicator, MPI port, TCP socket), handshake and protocol,
# point location, transfer operators J and S = Jᵀ. Linked by both programs (and by third-party solids).
# src/ is in layers, each a folder, each including only the ones before it (docs/developing.md):
#   supervision  deadlines, watchdogs, partner liveness, collective failure agreement
#   transport    links (MPI, TCP), connecting, tags and ABORT             (uses supervision)
#   protocol     handshake, message bodies, settings, time-step agreement, the `coupling` config
#                block and both programs' main() (uses transport)
#   transfer     point location, ghost cells, the operators J and S       (uses protocol)
# It reads the `coupling.transport` block both programs share (config) and holds both programs'
# main() error path (the command line of run, the clean stop), so it links all of common.
set(_coupler_common fsi::common)
file(GLOB_RECURSE _src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
if(_src)
  add_library(fsi_coupler STATIC ${_src})
  target_include_directories(fsi_coupler PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  # Private headers are included by layer: "transport/link.hpp".
  target_include_directories(fsi_coupler PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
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
