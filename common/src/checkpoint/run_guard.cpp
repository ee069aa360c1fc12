// RunGuard: the per-step checkpoint and stop decision, and where a restart reads from.
#include "fsi/common/run_guard.hpp"

#include <array>
#include <cstdio>
#include <sstream>

#include "fsi/common/log.hpp"
#include "fsi/common/mpi_utils.hpp"
#include "root_broadcast.hpp"

namespace fsi::common {

std::string config_fingerprint(std::string_view text) {
  // FNV-1a, 64 bit (offset basis and prime from the FNV reference).
  std::uint64_t hash = 14695981039346656037ULL;
  for (const char c : text) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 1099511628211ULL;
  }
  char hex[17];
  std::snprintf(hex, sizeof(hex), "%016llx", static_cast<unsigned long long>(hash));
  return std::string("fnv1a64:") + hex;
}

RunGuard::RunGuard(MPI_Comm comm, const CheckpointSettings& settings,
                   const std::filesystem::path& run_directory, CheckpointIdentity identity)
    : comm_(comm),
      settings_(settings),
      identity_(std::move(identity)),
      series_(comm, settings.directory.empty() ? run_directory / "checkpoints" : settings.directory,
              identity_.program, settings.keep),
      last_write_(std::chrono::steady_clock::now()) {
  install_stop_signal_handlers();
}

RunGuard::Decision RunGuard::after_step(std::int64_t step) {
  const bool by_steps = settings_.every_steps > 0 && step % settings_.every_steps == 0;
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - last_write_).count();
  const bool by_time_here = settings_.every_seconds > 0 && elapsed >= settings_.every_seconds;
  // One reduction for both questions: the signal (largest number wins) and "time is up anywhere".
  std::array<int, 2> local{pending_stop_signal(), by_time_here ? 1 : 0};
  std::array<int, 2> agreed{0, 0};
  MPI_Allreduce(local.data(), agreed.data(), 2, MPI_INT, MPI_MAX, comm_);
  Decision decision;
  decision.stop = StopRequest{agreed[0]};
  decision.checkpoint = by_steps || agreed[1] != 0 || (decision.stop && settings_.on_stop);
  return decision;
}

CheckpointWriter RunGuard::begin_checkpoint(std::int64_t step, double time) const {
  return series_.begin(identity_, step, time);
}

std::filesystem::path RunGuard::commit_checkpoint(CheckpointWriter& writer) {
  last_ = series_.commit(writer);
  last_write_ = std::chrono::steady_clock::now();
  log::info("checkpoint: step ", writer.step(), " written to ", last_->string());
  return *last_;
}

void RunGuard::stop(const StopRequest& request, std::int64_t step, double time) const {
  std::ostringstream message;
  message << "stopped by " << request.name() << " after step " << step << " (t = " << time
          << " s); ";
  if (last_) {
    message << "last checkpoint: " << last_->string() << "; resume with --restart "
            << series_.directory().string();
  } else {
    message << "no checkpoint was written (checkpoint.on_stop is off)";
  }
  throw RunStopped(message.str(), request.signal);
}

std::filesystem::path resolve_restart(MPI_Comm comm, const std::filesystem::path& path,
                                      std::string_view program) {
  std::string chosen, problem;
  if (comm_rank(comm) == 0) {
    std::error_code ec;
    if (std::filesystem::is_regular_file(path, ec)) {
      chosen = path.string();
    } else if (!std::filesystem::is_directory(path, ec)) {
      problem = path.string() + ": --restart names neither a checkpoint file nor a directory";
    } else {
      for (const auto& dir : {path, path / "checkpoints"}) {
        const auto all = list_checkpoints(dir, program);
        if (!all.empty()) {
          chosen = all.back().string();
          break;
        }
      }
      if (chosen.empty()) {
        problem = path.string() + ": no complete checkpoint of '" + std::string(program) + "' (" +
                  std::string(program) + "_<step>.h5) here or in " +
                  (path / "checkpoints").string() + "; .tmp files are incomplete and ignored";
      }
    }
  }
  // Every rank holds the same message now, so each may throw it without a collective check.
  problem = broadcast_from_root(comm, std::move(problem));
  FSI_CHECK(problem.empty(), problem);
  return broadcast_from_root(comm, std::move(chosen));
}

}  // namespace fsi::common
