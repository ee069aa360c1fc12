// CheckpointSeries and the directory queries: naming, keep-last-K, finding the newest complete one.
#include <algorithm>

#include "checkpoint_names.hpp"
#include "fsi/common/checkpoint.hpp"
#include "fsi/common/error.hpp"
#include "fsi/common/log.hpp"
#include "fsi/common/mpi_utils.hpp"
#include "root_broadcast.hpp"

namespace fsi::common {
namespace {

/// Remove "<prefix>_<digits>.h5.tmp" left by a run that crashed while writing a checkpoint.
void remove_stale_tmp_files(const std::filesystem::path& directory, const std::string& prefix) {
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(directory, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.ends_with(".tmp") &&
        checkpoint_names::step_of(name.substr(0, name.size() - 4), prefix)) {
      std::error_code ignored;
      std::filesystem::remove(entry.path(), ignored);
      log::info("checkpoint: removed ", entry.path().string(), " (left by an interrupted write)");
    }
  }
}

}  // namespace

CheckpointSeries::CheckpointSeries(MPI_Comm comm, std::filesystem::path directory,
                                   std::string prefix, int keep)
    : comm_(comm), directory_(std::move(directory)), prefix_(std::move(prefix)), keep_(keep) {
  std::string problem;
  if (keep_ < 1) {
    problem = directory_.string() + ": checkpoints to keep must be >= 1 (got " +
              std::to_string(keep_) + ")";
  } else if (!checkpoint_names::is_plain(prefix_)) {
    problem = directory_.string() + ": checkpoint prefix '" + prefix_ +
              "' must be letters, digits, '_', '-', '.'";
  } else if (comm_rank(comm_) == 0) {
    std::error_code ec;
    std::filesystem::create_directories(directory_, ec);
    if (ec) {
      problem =
          directory_.string() + ": cannot create the checkpoint directory (" + ec.message() + ")";
    } else {
      remove_stale_tmp_files(directory_, prefix_);
    }
  }
  collective_check(comm_, problem.empty(), problem);
}

std::filesystem::path CheckpointSeries::path_for(std::int64_t step) const {
  return directory_ / checkpoint_names::file_name(prefix_, step);
}

CheckpointWriter CheckpointSeries::begin(CheckpointIdentity identity, std::int64_t step,
                                         double time) const {
  return CheckpointWriter(comm_, path_for(step), std::move(identity), step, time);
}

std::filesystem::path CheckpointSeries::commit(CheckpointWriter& writer) const {
  const std::filesystem::path path = writer.commit();
  if (comm_rank(comm_) == 0) {
    // Deleting old checkpoints is housekeeping: a failure is worth a warning, not the run.
    const std::vector<std::filesystem::path> all = list_checkpoints(directory_, prefix_);
    for (std::size_t i = 0; i + static_cast<std::size_t>(keep_) < all.size(); ++i) {
      std::error_code ec;
      std::filesystem::remove(all[i], ec);
      if (ec) {
        log::warning("checkpoint: cannot delete old ", all[i].string(), " (", ec.message(), ")");
      }
    }
  }
  return path;
}

std::vector<std::filesystem::path> list_checkpoints(const std::filesystem::path& directory,
                                                    std::string_view prefix) {
  std::vector<std::pair<std::int64_t, std::filesystem::path>> found;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(directory, ec)) {
    const auto step = checkpoint_names::step_of(entry.path().filename().string(), prefix);
    std::error_code type_ec;
    if (step && entry.is_regular_file(type_ec)) {
      found.emplace_back(*step, entry.path());
    }
  }
  std::sort(found.begin(), found.end());
  std::vector<std::filesystem::path> paths;
  for (auto& [step, path] : found) {
    paths.push_back(std::move(path));
  }
  return paths;
}

std::optional<std::filesystem::path> find_latest_checkpoint(MPI_Comm comm,
                                                            const std::filesystem::path& directory,
                                                            std::string_view prefix) {
  // Rank 0 decides, so that every rank opens the same file even if a checkpoint appears meanwhile.
  std::string latest;
  if (comm_rank(comm) == 0) {
    const auto all = list_checkpoints(directory, prefix);
    latest = all.empty() ? "" : all.back().string();
  }
  latest = broadcast_from_root(comm, std::move(latest));
  if (latest.empty()) {
    return std::nullopt;
  }
  return std::filesystem::path(latest);
}

}  // namespace fsi::common
