#include "fsi/common/log.hpp"

#include <cstdio>

namespace fsi::common::log {
namespace {

struct State {
  std::string program = "fsi";
  MPI_Comm comm = MPI_COMM_NULL;
  Level level = Level::info;
  bool all_ranks = false;
};

State& state() {
  static State s;
  return s;
}

int rank_in(MPI_Comm comm) {
  int initialized = 0;
  MPI_Initialized(&initialized);
  if (initialized == 0 || comm == MPI_COMM_NULL) {
    return 0;
  }
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  return rank;
}

const char* tag(Level level) {
  switch (level) {
    case Level::debug: return "debug: ";
    case Level::info: return "";
    case Level::warning: return "warning: ";
    case Level::error: return "error: ";
  }
  return "";
}

}  // namespace

void configure(std::string_view program, MPI_Comm comm, Level level) {
  state().program = std::string(program);
  state().comm = comm;
  state().level = level;
}

void set_all_ranks(bool all_ranks) {
  state().all_ranks = all_ranks;
}
void set_level(Level level) {
  state().level = level;
}
Level level() {
  return state().level;
}

void write(Level level, const std::string& message) {
  const State& s = state();
  const int rank = rank_in(s.comm);
  if (rank != 0 && !s.all_ranks && level != Level::error) {
    return;
  }
  std::FILE* out = level >= Level::warning ? stderr : stdout;
  if (s.all_ranks) {
    std::fprintf(out, "[%s %d] %s%s\n", s.program.c_str(), rank, tag(level), message.c_str());
  } else {
    std::fprintf(out, "[%s] %s%s\n", s.program.c_str(), tag(level), message.c_str());
  }
  std::fflush(out);
}

}  // namespace fsi::common::log
