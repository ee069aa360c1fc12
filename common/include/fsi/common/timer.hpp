#pragma once
// Phase timers and the table printed at the end of a run.
//
//   Timers timers;
//   { ScopedTimer step(timers, "time step");
//     { ScopedTimer t(timers, "pressure solve"); solve(); }   // nested: "time step/pressure solve"
//   }
//   log::info("timings:\n", timers.table(comm));              // collective
//
// A phase is identified by its path of nested names, so the same name under two parents is two
// rows. The table has one row per phase (children indented under their parent): calls and total
// seconds (each the maximum over ranks), their ratio (mean per call), % of the wall time, and the
// load imbalance max/mean of the total over ranks. Phases still running are not counted.
#include <mpi.h>

#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace fsi::common {

/// @brief One row of the timer table, already reduced over ranks.
struct TimerRow {
  std::string path;              ///< "time step/pressure solve"
  int depth = 0;                 ///< nesting depth (0: top level)
  std::int64_t calls = 0;        ///< maximum over ranks
  double total_s = 0.0;          ///< maximum over ranks
  double mean_s = 0.0;           ///< total_s / calls (seconds per call)
  double percent_of_wall = 0.0;  ///< 100 total_s / wall_s
  double imbalance = 1.0;        ///< max over ranks / mean over ranks of total (1: balanced)
};

/// @brief A set of named, nestable phase timers on one rank.
class Timers {
 public:
  using Clock = std::function<double()>;  ///< seconds, monotonic

  /// @brief Start the wall clock of the run now (steady_clock, or `clock` for tests).
  explicit Timers(Clock clock = {});

  /// @brief Start phase `name` nested inside the running one. Prefer ScopedTimer.
  void start(std::string_view name);
  /// @brief Stop the innermost running phase.
  void stop();

  /// @brief Seconds since construction on this rank.
  [[nodiscard]] double wall_s() const;
  /// @brief Rows of this rank only (no communication), in first-start order, parents first.
  [[nodiscard]] std::vector<TimerRow> local_rows() const;
  /// @brief Rows reduced over `comm` (union of phases over ranks).
  /// @note Collective over `comm`; the result is valid on every rank.
  [[nodiscard]] std::vector<TimerRow> rows(MPI_Comm comm) const;
  /// @brief The table as text. @note Collective over `comm`.
  [[nodiscard]] std::string table(MPI_Comm comm) const;

 private:
  struct Phase {
    std::int64_t calls = 0;
    double total_s = 0.0;
    std::size_t order = 0;
  };
  struct Running {
    std::string path;
    double started_s = 0.0;
  };
  Clock clock_;
  double created_s_ = 0.0;
  std::map<std::string, Phase> phases_;
  std::vector<Running> running_;
};

/// @brief Format rows as an aligned text table (used by Timers::table; exposed for tests).
std::string format_timer_table(const std::vector<TimerRow>& rows, double wall_s);

/// @brief Times the enclosing scope as phase `name` of `timers` (stops on exceptions too).
class ScopedTimer {
 public:
  ScopedTimer(Timers& timers, std::string_view name) : timers_(timers) { timers_.start(name); }
  ~ScopedTimer() { timers_.stop(); }
  ScopedTimer(const ScopedTimer&) = delete;
  ScopedTimer& operator=(const ScopedTimer&) = delete;

 private:
  Timers& timers_;
};

}  // namespace fsi::common
