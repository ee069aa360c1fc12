#include "fsi/common/program_exit.hpp"

#include <mpi.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>
#include <thread>

#include "fsi/common/stderr_line.hpp"

namespace fsi::common {

void exit_without_finalize(std::string_view program, std::string_view message, bool first_rank,
                           ErrorScope scope) {
  std::string line = "error: " + std::string(message);
  const bool speak = first_rank || scope == ErrorScope::maybe_local;
  if (!first_rank && scope == ErrorScope::maybe_local) {
    // The error may be this rank's alone while the first rank waits in a collective call, and
    // then nobody else would report it. When it is collective instead, the first rank reports it
    // and leaves within this pause, and mpirun ends this process before it repeats the message.
    std::this_thread::sleep_for(std::chrono::seconds(3));
    int initialized = 0;
    MPI_Initialized(&initialized);
    if (initialized) {
      int world_rank = 0;
      MPI_Comm_rank(MPI_COMM_WORLD, &world_rank);
      line = "error on world rank " + std::to_string(world_rank) + ": " + std::string(message);
    }
  }
  if (speak)
    write_stderr_line(program, line);
  std::cout.flush();
  std::fflush(stdout);
  std::fflush(stderr);
  std::_Exit(1);
}

}  // namespace fsi::common
