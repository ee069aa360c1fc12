#pragma once
// The per-step guard of a long run: when to write a checkpoint ("every N steps or T seconds of
// wall time"), whether a stop was requested (SIGINT/SIGTERM), and where a restart reads from.
//
//   // config: checkpoint: {every_steps: 100, every_seconds: 600, keep: 2}
//   const CheckpointSettings cs = read_checkpoint_settings(root.block("checkpoint")
//                                     .doc("checkpoints for restart").or_empty());
//   RunGuard guard(comm, cs, run.path(), {.program = "fluid", .config_hash = hash});
//   if (cli.restart_dir) {
//     const CheckpointReader r(comm, resolve_restart(comm, *cli.restart_dir, "fluid"), "fluid");
//     ... r.read(...) ...
//   }
//   while (!done) {
//     solver.step(dt);
//     const RunGuard::Decision d = guard.after_step(solver.steps());     // one allreduce
//     if (d.checkpoint) {
//       CheckpointWriter w = guard.begin_checkpoint(solver.steps(), solver.time());
//       w.write(...);
//       guard.commit_checkpoint(w);
//     }
//     if (d.stop) guard.stop(d.stop, solver.steps(), solver.time());   // throws RunStopped
//   }
#include <mpi.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "fsi/common/checkpoint.hpp"
#include "fsi/common/error.hpp"
#include "fsi/common/run_stopped.hpp"  // RunStopped, thrown by stop()
#include "fsi/common/signals.hpp"

namespace fsi::common {

namespace config {
class Block;
}

/// @brief When and where checkpoints are written (config block `checkpoint`).
struct CheckpointSettings {
  std::int64_t every_steps = 0;  ///< write after every N-th step (0: never by step count)
  double every_seconds = 0;  ///< write when this much wall time passed since the last (0: never)
  int keep = 2;              ///< complete checkpoints kept (older ones are deleted)
  std::filesystem::path directory{};  ///< empty: "<run directory>/checkpoints"
  bool on_stop = true;                ///< write one when SIGINT/SIGTERM stops the run
  /// @brief True when checkpoints are written at some point (by steps, seconds or on stop).
  bool enabled() const { return every_steps > 0 || every_seconds > 0 || on_stop; }
};

/// @brief Read the `checkpoint` block: every_steps, every_seconds, keep, directory, on_stop
/// (documented at the line that reads each key; absent keys take the defaults above).
CheckpointSettings read_checkpoint_settings(config::Block block);

/// @brief "fnv1a64:<16 hex digits>" of `text` (the resolved config YAML): a short fingerprint for
/// CheckpointIdentity::config_hash, to tell on restart whether the config changed. Not a
/// cryptographic hash: it detects edits, not tampering.
std::string config_fingerprint(std::string_view text);

/// @brief Decides, once per step and identically on every rank, whether to checkpoint and stop.
class RunGuard {
 public:
  struct Decision {
    bool checkpoint = false;  ///< write a checkpoint of the state after this step now
    StopRequest stop{};       ///< stop after the checkpoint (if any): call stop()
  };

  /// @brief Installs the SIGINT/SIGTERM handlers; checkpoints go to settings.directory or
  /// run_directory/checkpoints, file prefix identity.program. @note Collective over comm.
  RunGuard(MPI_Comm comm, const CheckpointSettings& settings,
           const std::filesystem::path& run_directory, CheckpointIdentity identity);

  /// @brief After step `step` has completed: due by step count (step % every_steps == 0), by
  /// wall time (rank clocks differ: due when any rank says so), or on a stop request (when
  /// on_stop). One MPI_Allreduce. @note Collective over comm.
  Decision after_step(std::int64_t step);

  /// @brief Start the checkpoint of the state after `step`.
  CheckpointWriter begin_checkpoint(std::int64_t step, double time) const;
  /// @brief Commit it (rename, keep the last K), restart the wall-time clock, log the path.
  std::filesystem::path commit_checkpoint(CheckpointWriter& writer);

  /// @brief Throw RunStopped on every rank: "stopped by SIGTERM after step 120 (t = 0.3 s); last
  /// checkpoint: <path>; resume with --restart <dir>" (or "no checkpoint was written").
  [[noreturn]] void stop(const StopRequest& request, std::int64_t step, double time) const;

  const CheckpointSeries& series() const { return series_; }
  /// @brief The last checkpoint committed by this run, if any.
  const std::optional<std::filesystem::path>& last_checkpoint() const { return last_; }

 private:
  MPI_Comm comm_;
  CheckpointSettings settings_;
  CheckpointIdentity identity_;
  CheckpointSeries series_;
  std::chrono::steady_clock::time_point last_write_;
  std::optional<std::filesystem::path> last_;
};

/// @brief The checkpoint a `--restart PATH` names: PATH itself when it is a file, else the newest
/// complete checkpoint of `program` in PATH or in PATH/checkpoints (a run directory). Throws Error
/// on every rank naming the places searched when there is none, or what CheckpointReader refuses.
/// @note Collective over comm.
std::filesystem::path resolve_restart(MPI_Comm comm, const std::filesystem::path& path,
                                      std::string_view program);

}  // namespace fsi::common
