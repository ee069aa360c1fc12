#pragma once
// Logging: rank 0 of the program's communicator prints by default; every rank prints when
// set_all_ranks(true) (the --log-all-ranks option). Messages go to stdout (info) or stderr
// (warnings, errors), prefixed with the program name and, on multi-rank runs with all ranks on, the
// rank.
//
//   fsi::common::log::info("mesh: ", n, " nodes");
#include <mpi.h>

#include <sstream>
#include <string>
#include <string_view>

namespace fsi::common::log {

enum class Level { debug = 0, info = 1, warning = 2, error = 3 };

/// Configure once at start-up: program name ("fluid", "solid"), its communicator, the minimum
/// level.
void configure(std::string_view program, MPI_Comm comm, Level level = Level::info);
void set_all_ranks(bool all_ranks);
void set_level(Level level);
Level level();

/// Write one message (already formatted). Prints on rank 0 only unless all-ranks is on;
/// errors always print on the rank that raises them.
void write(Level level, const std::string& message);

template <class... Args>
std::string concat(const Args&... args) {
  std::ostringstream os;
  (os << ... << args);
  return os.str();
}

template <class... Args>
void debug(const Args&... args) {
  if (level() <= Level::debug)
    write(Level::debug, concat(args...));
}
template <class... Args>
void info(const Args&... args) {
  if (level() <= Level::info)
    write(Level::info, concat(args...));
}
template <class... Args>
void warning(const Args&... args) {
  write(Level::warning, concat(args...));
}
template <class... Args>
void error(const Args&... args) {
  write(Level::error, concat(args...));
}

}  // namespace fsi::common::log
