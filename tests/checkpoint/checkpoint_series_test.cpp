// The checkpoint directory: names, keep-last-K, atomicity (a .tmp is never taken for a
// checkpoint), the newest complete checkpoint, and what --restart PATH resolves to.
#include <gtest/gtest.h>

#include <fstream>

#include "checkpoint_test_utils.hpp"
#include "fsi/common/checkpoint.hpp"
#include "fsi/common/run_guard.hpp"

namespace fsi::test {
namespace {

using common::CheckpointLayout;
using common::CheckpointReader;
using common::CheckpointSeries;

std::vector<std::string> file_names(const std::vector<std::filesystem::path>& paths) {
  std::vector<std::string> names;
  for (const auto& p : paths) names.push_back(p.filename().string());
  return names;
}

void write_step(const CheckpointSeries& series, std::int64_t step) {
  auto w = series.begin({.program = "fluid"}, step, 0.1 * static_cast<double>(step));
  const auto layout = CheckpointLayout::replicated(MPI_COMM_WORLD, 4);
  w.write("u", layout, field_for(layout.local_global, 1), 1);
  series.commit(w);
}

void write_garbage(const std::filesystem::path& path) {
  if (common::comm_rank(MPI_COMM_WORLD) == 0) {
    std::ofstream(path) << "half a checkpoint";
  }
  MPI_Barrier(MPI_COMM_WORLD);
}

TEST(CheckpointSeries, KeepsTheLastK) {
  const auto dir = fresh_checkpoint_dir("keep");
  const CheckpointSeries series(MPI_COMM_WORLD, dir, "fluid", 2);
  EXPECT_EQ(series.path_for(7).filename(), "fluid_00000007.h5");
  for (const std::int64_t step : {5, 10, 15, 20, 100000000}) {
    write_step(series, step);
  }
  MPI_Barrier(MPI_COMM_WORLD);
  // Ordered by step, not by name: 100000000 has nine digits.
  EXPECT_EQ(file_names(common::list_checkpoints(dir, "fluid")),
            (std::vector<std::string>{"fluid_00000020.h5", "fluid_100000000.h5"}));
  const auto latest = common::find_latest_checkpoint(MPI_COMM_WORLD, dir, "fluid");
  ASSERT_TRUE(latest);
  EXPECT_EQ(CheckpointReader(MPI_COMM_WORLD, *latest, "fluid").step(), 100000000);
}

TEST(CheckpointSeries, HalfWrittenTmpIsIgnoredAndCleanedUp) {
  const auto dir = fresh_checkpoint_dir("atomic");
  {
    const CheckpointSeries series(MPI_COMM_WORLD, dir, "fluid", 3);
    write_step(series, 1);
  }
  // A crash while writing step 2 leaves fluid_00000002.h5.tmp: never a checkpoint.
  write_garbage(dir / "fluid_00000002.h5.tmp");
  EXPECT_EQ(file_names(common::list_checkpoints(dir, "fluid")),
            (std::vector<std::string>{"fluid_00000001.h5"}));
  const auto latest = common::find_latest_checkpoint(MPI_COMM_WORLD, dir, "fluid");
  ASSERT_TRUE(latest);
  EXPECT_EQ(latest->filename(), "fluid_00000001.h5");
  EXPECT_EQ(common::resolve_restart(MPI_COMM_WORLD, dir, "fluid").filename(), "fluid_00000001.h5");
  // The next run's series removes the stale .tmp, and leaves other programs' files alone.
  write_garbage(dir / "solid_00000002.h5.tmp");
  const CheckpointSeries again(MPI_COMM_WORLD, dir, "fluid", 3);
  MPI_Barrier(MPI_COMM_WORLD);
  EXPECT_FALSE(std::filesystem::exists(dir / "fluid_00000002.h5.tmp"));
  EXPECT_TRUE(std::filesystem::exists(dir / "solid_00000002.h5.tmp"));
}

TEST(CheckpointSeries, AbandonedWriterLeavesNoCheckpoint) {
  const auto dir = fresh_checkpoint_dir("abandoned");
  const CheckpointSeries series(MPI_COMM_WORLD, dir, "fluid", 2);
  {
    auto w = series.begin({.program = "fluid"}, 3, 0.3);
    const auto layout = CheckpointLayout::replicated(MPI_COMM_WORLD, 4);
    w.write("u", layout, field_for(layout.local_global, 1), 1);
    // Until commit() the final name does not exist; only the .tmp does.
    MPI_Barrier(MPI_COMM_WORLD);
    EXPECT_FALSE(std::filesystem::exists(series.path_for(3)));
    EXPECT_TRUE(std::filesystem::exists(dir / "fluid_00000003.h5.tmp"));
  }  // destroyed without commit()
  MPI_Barrier(MPI_COMM_WORLD);
  EXPECT_FALSE(std::filesystem::exists(series.path_for(3)));
  EXPECT_FALSE(std::filesystem::exists(dir / "fluid_00000003.h5.tmp"));
  EXPECT_FALSE(common::find_latest_checkpoint(MPI_COMM_WORLD, dir, "fluid"));
}

TEST(CheckpointSeries, ListIgnoresOtherNames) {
  const auto dir = fresh_checkpoint_dir("names");
  for (const char* name : {"fluid_12.h5.tmp", "fluid_x1.h5", "fluid_.h5", "fluidic_00000001.h5",
                           "fluid_00000001.h5.bak", "solid_00000004.h5", "fluid_-1.h5"}) {
    write_garbage(dir / name);
  }
  EXPECT_TRUE(common::list_checkpoints(dir, "fluid").empty());
  EXPECT_TRUE(common::list_checkpoints(dir / "absent", "fluid").empty());
  EXPECT_EQ(file_names(common::list_checkpoints(dir, "solid")),
            (std::vector<std::string>{"solid_00000004.h5"}));
}

TEST(CheckpointSeries, ResolveRestartAcceptsFileDirectoryOrRunDirectory) {
  const auto run = fresh_checkpoint_dir("resolve");
  const CheckpointSeries series(MPI_COMM_WORLD, run / "checkpoints", "fluid", 2);
  write_step(series, 4);
  write_step(series, 8);
  const auto newest = run / "checkpoints" / "fluid_00000008.h5";
  const auto older = run / "checkpoints" / "fluid_00000004.h5";
  EXPECT_EQ(common::resolve_restart(MPI_COMM_WORLD, run, "fluid"), newest);
  EXPECT_EQ(common::resolve_restart(MPI_COMM_WORLD, run / "checkpoints", "fluid"), newest);
  EXPECT_EQ(common::resolve_restart(MPI_COMM_WORLD, older, "fluid"), older);
  const std::string none = error_of([&] { common::resolve_restart(MPI_COMM_WORLD, run, "solid"); });
  EXPECT_NE(none.find("no complete checkpoint of 'solid'"), std::string::npos) << none;
  const std::string missing =
      error_of([&] { common::resolve_restart(MPI_COMM_WORLD, run / "nowhere", "fluid"); });
  EXPECT_NE(missing.find("neither a checkpoint file nor a directory"), std::string::npos)
      << missing;
}

TEST(CheckpointSeries, RefusesBadKeepAndPrefix) {
  const auto dir = fresh_checkpoint_dir("bad_series");
  EXPECT_NE(error_of([&] {
              CheckpointSeries(MPI_COMM_WORLD, dir, "fluid", 0);
            }).find("checkpoints to keep must be >= 1 (got 0)"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              CheckpointSeries(MPI_COMM_WORLD, dir, "../fluid", 1);
            }).find("prefix '../fluid'"),
            std::string::npos);
}

}  // namespace
}  // namespace fsi::test
