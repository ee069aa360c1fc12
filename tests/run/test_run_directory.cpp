// Output directory: default location, marker, refusal, --force, atomic writes (on 1 and 2 ranks).
#include <gtest/gtest.h>
#include <mpi.h>
#include <yaml-cpp/yaml.h>

#include <fstream>
#include <sstream>

#include "fsi/common/error.hpp"
#include "fsi/common/run_directory.hpp"

namespace {

namespace fs = std::filesystem;
using fsi::common::Error;
using fsi::common::RunDirectory;

std::string slurp(const fs::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// A fresh directory for this test and rank count (np1 and np2 may run at the same time), inside
// the test's working directory (the build tree's tests/), so that two build trees never collide.
fs::path scratch(const std::string& name) {
  int size = 1;
  int rank = 0;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  const fs::path dir = fs::current_path() / "scratch_config" /
                       ("run_directory_" + name + "_np" + std::to_string(size));
  if (rank == 0) {
    fs::remove_all(dir);
  }
  MPI_Barrier(MPI_COMM_WORLD);
  return dir;
}

TEST(RunDirectory, DefaultIsOutSlashTheConfigFolderName) {
  EXPECT_EQ(fsi::common::default_output_directory("configs/dfg-2d-1/fluid.yaml"),
            fs::path("out/dfg-2d-1"));
  EXPECT_EQ(fsi::common::default_output_directory("configs/dfg-2d-1/../turek-hron/solid.yaml"),
            fs::path("out/turek-hron"));
  EXPECT_EQ(fsi::common::default_output_directory("fluid.yaml"),
            fs::path("out") / fs::current_path().filename());
  EXPECT_EQ(fsi::common::default_output_directory("/fluid.yaml"), fs::path("out/run"));
}

TEST(RunDirectory, CreatesWritesMarkerRefusesReuseUnlessForced) {
  const fs::path base = scratch("refuse");
  const fs::path dir = base / "out" / "scene";
  const RunDirectory::Options fluid{
      "fluid", false, "configs/scene/fluid.yaml", {"fluid", "configs/scene/fluid.yaml"}};
  const RunDirectory first = RunDirectory::create(MPI_COMM_WORLD, dir, fluid);
  EXPECT_FALSE(first.reused());
  EXPECT_EQ(first.path(), dir);
  const YAML::Node marker = YAML::LoadFile((dir / "fluid.run.yaml").string());
  EXPECT_EQ(marker["program"].as<std::string>(), "fluid");
  EXPECT_EQ(marker["config_file"].as<std::string>(), "configs/scene/fluid.yaml");
  int size = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  EXPECT_EQ(marker["ranks"].as<int>(), size);
  EXPECT_EQ(marker["command_line"].size(), 2u);

  // Every rank gets the same Error, so no rank is left waiting in a collective.
  try {
    RunDirectory::create(MPI_COMM_WORLD, dir, fluid);
    ADD_FAILURE() << "reuse without --force was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()),
              dir.string() +
                  ": holds the results of an earlier fluid run (fluid.run.yaml); "
                  "choose another directory with --output, or pass --force to reuse it "
                  "(files are then overwritten)");
  }

  RunDirectory::Options forced = fluid;
  forced.force = true;
  EXPECT_TRUE(RunDirectory::create(MPI_COMM_WORLD, dir, forced).reused());

  // The partner program of a coupled run shares the directory.
  const RunDirectory::Options solid{"solid", false, "configs/scene/solid.yaml", {}};
  EXPECT_FALSE(RunDirectory::create(MPI_COMM_WORLD, dir, solid).reused());
  MPI_Barrier(MPI_COMM_WORLD);
}

TEST(RunDirectory, RefusesAPathThatIsAFile) {
  const fs::path base = scratch("file");
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank == 0) {
    fs::create_directories(base);
    std::ofstream(base / "taken") << "x";
  }
  MPI_Barrier(MPI_COMM_WORLD);
  EXPECT_THROW(RunDirectory::create(MPI_COMM_WORLD, base / "taken", {"fluid", false, {}, {}}),
               Error);
}

TEST(RunDirectory, AtomicWriteReplacesAndLeavesNoTemporary) {
  const fs::path base = scratch("atomic");
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  const RunDirectory run = RunDirectory::create(MPI_COMM_WORLD, base, {"fluid", false, {}, {}});
  if (rank == 0) {
    run.write_file("config.resolved.yaml", "a: 1\n");
    run.write_file("config.resolved.yaml", "a: 2\n");
    EXPECT_EQ(slurp(base / "config.resolved.yaml"), "a: 2\n");
    EXPECT_FALSE(fs::exists(base / "config.resolved.yaml.tmp"));
    try {
      fsi::common::write_file_atomically(base / "missing" / "x.yaml", "x");
      ADD_FAILURE() << "write into a missing directory was accepted";
    } catch (const Error& e) {
      EXPECT_EQ(std::string(e.what()).rfind((base / "missing" / "x.yaml.tmp").string() +
                                                ": cannot create file (No such file or directory)",
                                            0),
                0u)
          << e.what();
    }
  }
  MPI_Barrier(MPI_COMM_WORLD);
}

}  // namespace
