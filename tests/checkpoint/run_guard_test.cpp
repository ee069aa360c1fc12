// The per-step guard: checkpoint triggers (every N steps, every T seconds agreed over the ranks),
// stop requests from SIGTERM/SIGINT agreed over the ranks, the stop error, the config block.
#include "fsi/common/run_guard.hpp"

#include <gtest/gtest.h>

#include <csignal>

#include "checkpoint_test_utils.hpp"
#include "fsi/common/config.hpp"
#include "fsi/common/signals.hpp"

namespace fsi::test {
namespace {

using common::CheckpointSettings;
using common::RunGuard;

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(RunGuard, CheckpointEveryNSteps) {
  const auto dir = fresh_checkpoint_dir("every_steps");
  common::clear_stop_signal();
  RunGuard guard(MPI_COMM_WORLD, {.every_steps = 3, .on_stop = false}, dir, {.program = "fluid"});
  std::vector<std::int64_t> due;
  for (std::int64_t step = 1; step <= 10; ++step) {
    const auto decision = guard.after_step(step);
    EXPECT_FALSE(decision.stop);
    if (decision.checkpoint)
      due.push_back(step);
  }
  EXPECT_EQ(due, (std::vector<std::int64_t>{3, 6, 9}));
}

TEST(RunGuard, WallTimeDecisionIsAgreedOnAllRanks) {
  // Only rank 0's clock runs out (every_seconds tiny there, huge elsewhere): all ranks must still
  // take the same decision, or the collective checkpoint write would hang.
  const auto dir = fresh_checkpoint_dir("every_seconds");
  const bool root = common::comm_rank(MPI_COMM_WORLD) == 0;
  RunGuard guard(MPI_COMM_WORLD, {.every_seconds = root ? 1e-9 : 1e9, .on_stop = false}, dir,
                 {.program = "fluid"});
  const auto first = guard.after_step(1);
  EXPECT_TRUE(first.checkpoint);
  auto w = guard.begin_checkpoint(1, 0.1);
  const auto path = guard.commit_checkpoint(w);
  EXPECT_EQ(path.filename(), "fluid_00000001.h5");
  ASSERT_TRUE(guard.last_checkpoint());
  EXPECT_EQ(*guard.last_checkpoint(), path);
  // Nobody's clock: no checkpoint.
  RunGuard never(MPI_COMM_WORLD, {.every_seconds = 1e9, .on_stop = false}, dir / "never",
                 {.program = "fluid"});
  EXPECT_FALSE(never.after_step(1).checkpoint);
}

TEST(Signals, RaisedSigtermIsAgreedOnAllRanks) {
  common::install_stop_signal_handlers();
  common::clear_stop_signal();
  EXPECT_FALSE(common::stop_requested(MPI_COMM_WORLD));
  // The last rank receives SIGTERM (as when a batch system signals one node first).
  const bool last = common::comm_rank(MPI_COMM_WORLD) == common::comm_size(MPI_COMM_WORLD) - 1;
  if (last) {
    std::raise(SIGTERM);  // handled: the process keeps running
    EXPECT_EQ(common::pending_stop_signal(), SIGTERM);
  }
  const common::StopRequest stop = common::stop_requested(MPI_COMM_WORLD);
  EXPECT_TRUE(stop);
  EXPECT_EQ(stop.signal, SIGTERM);
  EXPECT_EQ(stop.name(), "SIGTERM");
  common::clear_stop_signal();
  EXPECT_FALSE(common::stop_requested(MPI_COMM_WORLD));
}

TEST(Signals, SigintOnRankZero) {
  common::install_stop_signal_handlers();
  common::clear_stop_signal();
  if (common::comm_rank(MPI_COMM_WORLD) == 0) {
    std::raise(SIGINT);
  }
  const common::StopRequest stop = common::stop_requested(MPI_COMM_WORLD);
  EXPECT_EQ(stop.signal, SIGINT);
  EXPECT_EQ(stop.name(), "SIGINT");
  common::clear_stop_signal();
}

TEST(RunGuard, StopWritesACheckpointAndThrowsRunStopped) {
  const auto dir = fresh_checkpoint_dir("stop");
  RunGuard guard(MPI_COMM_WORLD, {}, dir, {.program = "solid"});  // defaults: on_stop
  common::clear_stop_signal();
  EXPECT_FALSE(guard.after_step(1).checkpoint);
  if (common::comm_rank(MPI_COMM_WORLD) == 0) {
    std::raise(SIGTERM);
  }
  const auto decision = guard.after_step(2);
  EXPECT_TRUE(decision.checkpoint);
  ASSERT_TRUE(decision.stop);
  auto w = guard.begin_checkpoint(2, 0.02);
  guard.commit_checkpoint(w);
  try {
    guard.stop(decision.stop, 2, 0.02);
    ADD_FAILURE() << "stop() returned";
  } catch (const common::RunStopped& e) {
    const std::string message = e.what();
    EXPECT_TRUE(contains(message, "stopped by SIGTERM after step 2 (t = 0.02 s)")) << message;
    EXPECT_TRUE(contains(message, "solid_00000002.h5")) << message;
    EXPECT_TRUE(contains(message, "resume with --restart")) << message;
    EXPECT_EQ(e.exit_code(), 128 + SIGTERM);
  }
  common::clear_stop_signal();
}

TEST(RunGuard, StopWithoutCheckpointSaysSo) {
  const auto dir = fresh_checkpoint_dir("stop_without");
  const RunGuard guard(MPI_COMM_WORLD, {.on_stop = false}, dir, {.program = "fluid"});
  const std::string message = error_of([&] { guard.stop({SIGINT}, 7, 1.5); });
  EXPECT_TRUE(contains(message, "stopped by SIGINT after step 7")) << message;
  EXPECT_TRUE(contains(message, "no checkpoint was written")) << message;
}

TEST(ConfigFingerprint, KnownValuesAndSensitivity) {
  // Reference values of 64-bit FNV-1a: the empty string gives the offset basis; "a" from the
  // published test vectors.
  EXPECT_EQ(common::config_fingerprint(""), "fnv1a64:cbf29ce484222325");
  EXPECT_EQ(common::config_fingerprint("a"), "fnv1a64:af63dc4c8601ec8c");
  EXPECT_NE(common::config_fingerprint("time: {dt: 1e-3}"),
            common::config_fingerprint("time: {dt: 2e-3}"));
}

CheckpointSettings settings_from(const std::string& yaml) {
  const auto doc = common::config::Document::from_string(yaml, "test.yaml");
  return common::config::read(doc, "test", [](common::config::Block& root) {
    return common::read_checkpoint_settings(root.block("checkpoint").or_empty());
  });
}

TEST(CheckpointSettings, DefaultsAndValues) {
  const CheckpointSettings defaults = settings_from("{}");
  EXPECT_EQ(defaults.every_steps, 0);
  EXPECT_EQ(defaults.every_seconds, 0.0);
  EXPECT_EQ(defaults.keep, 2);
  EXPECT_TRUE(defaults.directory.empty());
  EXPECT_TRUE(defaults.on_stop);
  const CheckpointSettings set = settings_from(
      "checkpoint: {every_steps: 50, every_seconds: 600, keep: 3, directory: ck, on_stop: false}");
  EXPECT_EQ(set.every_steps, 50);
  EXPECT_EQ(set.every_seconds, 600.0);
  EXPECT_EQ(set.keep, 3);
  EXPECT_EQ(set.directory, "ck");
  EXPECT_FALSE(set.on_stop);
}

TEST(CheckpointSettings, BadValuesNameTheKey) {
  const std::string keep = error_of([] { settings_from("checkpoint: {keep: 0}"); });
  EXPECT_TRUE(contains(keep, "test.yaml:1:20")) << keep;
  EXPECT_TRUE(contains(keep, "checkpoint.keep")) << keep;
  const std::string steps = error_of([] { settings_from("checkpoint: {every_steps: -5}"); });
  EXPECT_TRUE(contains(steps, "checkpoint.every_steps")) << steps;
  const std::string unknown = error_of([] { settings_from("checkpoint: {evry_steps: 5}"); });
  EXPECT_TRUE(contains(unknown, "evry_steps")) << unknown;
  EXPECT_TRUE(contains(unknown, "every_steps")) << unknown;  // the "did you mean"
}

}  // namespace
}  // namespace fsi::test
