#pragma once
// Leaving a program whose partner has vanished (fsi::coupler::PartnerGone), or whose partner
// waits for it in a collective call of an MPMD job's shared world (fsi::coupler::
// ErrorBeforeCoupling, or any error before a driver runs). MPI_Finalize would wait for the
// partner's processes until mpirun ends the job, and MPI_Abort waits for mpirun's answer, which a
// busy mpirun (odls_base_sigkill_timeout) gives late: neither is safe. The outputs are closed
// already by the code that threw.
#include <string_view>

namespace fsi::common {

/// @brief Whether every rank of the program has the error.
enum class ErrorScope {
  /// thrown on every rank alike (a partner that is gone): the first rank reports it, the others
  /// leave silently at once
  collective,
  /// may be one rank's alone (an error before the coupling, ErrorBeforeCoupling): the first rank
  /// reports it at once; any other rank waits 3 s, then reports it with its world rank. If the
  /// error is collective, the first rank has left by then and mpirun has ended this process
  /// (nothing handles SIGTERM before the time-step agreement), so it is reported once; if it is
  /// this rank's alone, it is not lost.
  maybe_local,
};

/// @brief Report "<program>: error: <message>" on stderr as `scope` says, flush stdout and end the
/// process with status 1 (std::_Exit). `first_rank`: the rank that speaks for the program
/// (first_rank_of_program()).
[[noreturn]] void exit_without_finalize(std::string_view program, std::string_view message,
                                        bool first_rank, ErrorScope scope);

}  // namespace fsi::common
