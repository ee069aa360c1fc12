// The whole workflow of docs/operations.md on a toy time loop, exactly as a program's hooks use
// the library: a run is stopped by SIGTERM in the middle (checkpoint on stop, RunStopped with exit
// code 143), resumed with resolve_restart on another rank count, and ends in the same state, bit
// for bit, as the uninterrupted run.
#include <gtest/gtest.h>

#include <cmath>
#include <csignal>
#include <optional>

#include "checkpoint_test_utils.hpp"
#include "fsi/common/distributed_mesh.hpp"
#include "fsi/common/run_guard.hpp"
#include "test_meshes.hpp"

namespace fsi::test {
namespace {

using common::CheckpointLayout;

constexpr std::int64_t kSteps = 12;
constexpr double kDt = 0.05;

struct ToyResult {
  std::vector<double> u;  ///< per local node
  std::vector<std::int64_t> global;
  double time = 0;
};

/// A node-local nonlinear update (so that its bits do not depend on the partition), run with the
/// guard hooks. stop_after: the last rank raises SIGTERM during that step (a signal from outside).
ToyResult run_toy(MPI_Comm comm, const std::filesystem::path& run_dir,
                  std::optional<std::filesystem::path> restart, std::int64_t stop_after) {
  const common::DistributedMesh mesh = common::distribute(unit_square_tri3(6), comm);
  const auto nodes = CheckpointLayout::nodes(mesh);
  std::vector<double> u(nodes.local_global.size());
  for (std::size_t i = 0; i < u.size(); ++i) u[i] = mesh.local.node(static_cast<int>(i))[0];
  double t = 0;
  std::int64_t step = 0;
  common::RunGuard guard(comm, {.every_steps = 5}, run_dir, {.program = "toy"});
  if (restart) {
    const common::CheckpointReader r(comm, common::resolve_restart(comm, *restart, "toy"), "toy");
    r.read("u", nodes, u, 1);
    t = r.time();
    step = r.step();
  }
  while (step < kSteps) {
    for (std::size_t i = 0; i < u.size(); ++i) {
      u[i] += kDt * std::sin(u[i] + mesh.local.node(static_cast<int>(i))[1] + t);
    }
    t += kDt;
    ++step;
    if (step == stop_after && common::comm_rank(comm) == common::comm_size(comm) - 1) {
      std::raise(SIGTERM);
    }
    const auto decision = guard.after_step(step);
    if (decision.checkpoint) {
      auto w = guard.begin_checkpoint(step, t);
      w.write("u", nodes, u, 1);
      guard.commit_checkpoint(w);
    }
    if (decision.stop) {
      guard.stop(decision.stop, step, t);
    }
  }
  return {u, mesh.global_node, t};
}

/// The state as a function of the global node, from all ranks (an entry no rank holds stays -inf
/// and makes the comparison fail).
std::vector<double> by_global_node(MPI_Comm comm, const ToyResult& r, std::int64_t n) {
  std::vector<double> mine(static_cast<std::size_t>(n), -HUGE_VAL), all(mine.size());
  for (std::size_t i = 0; i < r.u.size(); ++i) mine[r.global[i]] = r.u[i];
  MPI_Allreduce(mine.data(), all.data(), static_cast<int>(n), MPI_DOUBLE, MPI_MAX, comm);
  return all;
}

TEST(RestartWorkflow, StoppedBySigtermAndResumedOnEveryRankCountMatchesBitForBit) {
  const int size = common::comm_size(MPI_COMM_WORLD);
  const std::int64_t n = unit_square_tri3(6).num_nodes();
  const auto base = fresh_checkpoint_dir("workflow");
  common::clear_stop_signal();
  const ToyResult reference = run_toy(MPI_COMM_WORLD, base / "uninterrupted", std::nullopt, -1);
  const std::vector<double> expected = by_global_node(MPI_COMM_WORLD, reference, n);

  for (int k = 1; k <= size; ++k) {
    const auto run = base / ("stopped_then_resumed_on_" + std::to_string(k));
    try {
      run_toy(MPI_COMM_WORLD, run, std::nullopt, 7);
      ADD_FAILURE() << "the run was not stopped";
    } catch (const common::RunStopped& e) {
      EXPECT_EQ(e.exit_code(), 143);
      EXPECT_NE(std::string(e.what()).find("stopped by SIGTERM after step 7"), std::string::npos)
          << e.what();
    }
    common::clear_stop_signal();
    // Steps 5 (every_steps) and 7 (on stop) were written; the restart takes the newest.
    EXPECT_EQ(common::list_checkpoints(run / "checkpoints", "toy").size(), 2u);
    MPI_Comm sub = MPI_COMM_NULL;
    const int rank = common::comm_rank(MPI_COMM_WORLD);
    MPI_Comm_split(MPI_COMM_WORLD, rank < k ? 0 : MPI_UNDEFINED, rank, &sub);
    ToyResult resumed;
    if (sub != MPI_COMM_NULL) {
      resumed = run_toy(sub, run / "resumed", run, -1);
      MPI_Comm_free(&sub);
    }
    // Gather the resumed state (ranks outside the sub-communicator contribute nothing).
    const std::vector<double> got = by_global_node(MPI_COMM_WORLD, resumed, n);
    EXPECT_EQ(bit_differences(got, expected), 0) << "resumed on " << k << " of " << size;
    if (rank < k) {
      EXPECT_EQ(resumed.time, reference.time);  // t restored exactly, then the same additions
    }
  }
}

}  // namespace
}  // namespace fsi::test
