#pragma once
// Two tiers of checks:
//  * FSI_CHECK: user errors (bad config, bad mesh, unstable run). Always on; throws
//    fsi::common::Error, whose message says what and where. Only main() catches, prints, flushes
//    the output and exits non-zero.
//  * FSI_ASSERT: internal invariants. Always on too (the cost is negligible outside inner loops);
//    throws InternalError naming the source location, the condition and the MPI rank.
#include <sstream>
#include <stdexcept>
#include <string>

namespace fsi::common {

/// A problem with the user's input or run (config, mesh, instability): message is for the user.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& what) : std::runtime_error(what) {}
};

/// Writing the run's output failed (qoi.csv, summary.yaml, XDMF/HDF5, a checkpoint): a full disk,
/// a file size limit, a removed directory. The message names the file and the operating system's
/// error. The run cannot go on without losing what it computes, so the programs end the whole job
/// (coupler/src/protocol/program_main.cpp). `on_every_rank`: every rank of the program raised it
/// (a collective check), or this rank alone (a file only rank 0 writes).
class OutputFailed : public Error {
 public:
  OutputFailed(const std::string& what, bool on_every_rank)
      : Error(what), on_every_rank_(on_every_rank) {}
  [[nodiscard]] bool on_every_rank() const { return on_every_rank_; }

 private:
  bool on_every_rank_;
};

/// A broken invariant inside the code: a bug, not a user error.
class InternalError : public std::logic_error {
 public:
  explicit InternalError(const std::string& what) : std::logic_error(what) {}
};

[[noreturn]] void throw_internal_error(const char* file, int line, const char* condition,
                                       const std::string& message);

}  // namespace fsi::common

/// Throw fsi::common::Error with a streamed message when cond is false: FSI_CHECK(dt > 0, "dt " <<
/// dt);
#define FSI_CHECK(cond, stream_message)                \
  do {                                                 \
    if (!(cond)) {                                     \
      std::ostringstream fsi_check_os_;                \
      fsi_check_os_ << stream_message;                 \
      throw ::fsi::common::Error(fsi_check_os_.str()); \
    }                                                  \
  } while (false)

/// Throw fsi::common::Error unconditionally with a streamed message.
#define FSI_FAIL(stream_message) FSI_CHECK(false, stream_message)

/// Invariant check; throws InternalError with file, line, condition and rank.
#define FSI_ASSERT(cond, stream_message)                                                    \
  do {                                                                                      \
    if (!(cond)) {                                                                          \
      std::ostringstream fsi_assert_os_;                                                    \
      fsi_assert_os_ << stream_message;                                                     \
      ::fsi::common::throw_internal_error(__FILE__, __LINE__, #cond, fsi_assert_os_.str()); \
    }                                                                                       \
  } while (false)
