#pragma once
// Leaving a program whose partner has vanished (fsi::coupler::PartnerGone), or whose partner
// waits for it in a collective call of an MPMD job's shared world (fsi::coupler::
// ErrorBeforeCoupling, or any error before a driver runs). MPI_Finalize would wait for the
// partner's processes until mpirun ends the job, and MPI_Abort waits for mpirun's answer, which a
// busy mpirun (odls_base_sigkill_timeout) gives late: neither is safe. The outputs are closed
// already by the code that threw.
#include <string_view>

namespace fsi::common {

/// @brief Report "<program>: error: <message>" on stderr, flush stdout and end the process with
/// status 1 at once (std::_Exit). `first_rank`: the rank that speaks for the program
/// (first_rank_of_program()). Any other rank waits 3 s first and then reports the error with its
/// world rank: a collective error is so reported once (mpirun ends this process when the first
/// rank leaves), and an error of this rank alone is not lost.
[[noreturn]] void exit_without_finalize(std::string_view program, std::string_view message,
                                        bool first_rank);

}  // namespace fsi::common
