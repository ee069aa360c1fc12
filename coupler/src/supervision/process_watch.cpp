// Partner process liveness (process_watch.hpp).
#include "supervision/process_watch.hpp"

#include <unistd.h>

#include <cerrno>
#include <csignal>

namespace fsi::coupler::detail {

ProcessId this_process() {
  char name[256] = {};
  gethostname(name, sizeof(name) - 1);
  return {name, static_cast<long>(getpid())};
}

bool process_gone(const ProcessId& process) {
  if (process.pid <= 0 || process.host != this_process().host)
    return false;
  return kill(static_cast<pid_t>(process.pid), 0) != 0 && errno == ESRCH;
}

}  // namespace fsi::coupler::detail
