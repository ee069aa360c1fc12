#pragma once
// A progress report for long runs: simulated time, steps/s and the estimated time to the end
// (ETA = elapsed wall time x remaining / done simulated time, measured from construction).
//
//   Progress progress(comm, {.label = "fluid", .t_start = 0.0, .t_end = cfg.t_end});
//   for (...) { step(); progress.update(n, t); }
//   progress.finish(n, t);
//
// When stdout is a terminal (and the program was not started by mpirun, whose forwarded stdout is
// always a pseudo-terminal), a live bar is redrawn in place ('\r') at most every `redraw_s`;
// otherwise (logs, batch jobs) a plain line is printed every `interval_s` seconds of wall time.
// Only rank 0 of `comm` prints. update() is cheap (one clock read) when nothing is due.
#include <mpi.h>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <optional>
#include <string>

namespace fsi::common {

/// @brief Progress of a run from t_start to t_end of simulated time.
class Progress {
 public:
  struct Options {
    std::string label = "progress";   ///< line prefix: "[label] "
    double t_start = 0.0;             ///< simulated start time, s
    double t_end = 1.0;               ///< simulated end time, s (> t_start)
    std::int64_t step_start = 0;      ///< step count at t_start (non-zero on restart)
    double interval_s = 10.0;         ///< plain mode: wall seconds between lines
    double redraw_s = 0.2;            ///< live mode: wall seconds between redraws
    std::optional<bool> live{};       ///< force live/plain (default: isatty(stdout))
    std::ostream* out = nullptr;      ///< default std::cout
    std::function<double()> clock{};  ///< wall seconds, monotonic (default steady_clock)
  };

  /// @brief Not collective: only queries the rank.
  Progress(MPI_Comm comm, Options options);

  /// @brief Report that step `step` reached simulated time `t`; prints when a report is due.
  void update(std::int64_t step, double t);
  /// @brief Print the final line (and end the live bar with a newline).
  void finish(std::int64_t step, double t);

  /// @brief The text of a report at (step, t) now, without printing (for tests and logs).
  [[nodiscard]] std::string line(std::int64_t step, double t) const;

 private:
  Options options_;
  bool printing_ = false;      // rank 0 only
  bool live_ = false;          // redraw in place
  bool bar_open_ = false;      // a live bar is on screen without its newline
  double wall_start_s_ = 0.0;  // rates and ETA are measured from construction
  double last_print_s_ = 0.0;
  std::size_t last_width_ = 0;  // live: length of the previous bar, to blank its remnants
  [[nodiscard]] double now() const;
  [[nodiscard]] std::string status(std::int64_t step, double t, bool done) const;
  void emit(const std::string& text);
};

/// @brief "12.3s", "4m05s", "2h03m": a wall duration for humans.
std::string format_duration(double seconds);

}  // namespace fsi::common
