// summary.yaml: values read back exactly by a YAML parser; atomic replacement; key validation.
#include "fsi/common/summary_writer.hpp"

#include <gtest/gtest.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <limits>

#include "fsi/common/atomic_file.hpp"
#include "fsi/common/error.hpp"
#include "io_test_utils.hpp"

namespace fsi::test {
namespace {

using common::SummaryWriter;

int rank() {
  return common::comm_rank(MPI_COMM_WORLD);
}

TEST(SummaryWriter, ValuesReadBackExactly) {
  const auto file = fresh_output_dir("summary") / "summary.yaml";
  SummaryWriter summary;
  const double drag = 5.579535865872913;
  summary.set("drag_max", drag);
  summary.set("one", 1.0);
  summary.set("huge", 1e20);
  summary.set("tiny", 5e-324);
  summary.set("steps", std::int64_t{8000});
  summary.set("ranks", 3);
  summary.set("converged", true);
  summary.set("scene", "dfg-2d-2");  // a literal must be a string, not a bool
  summary.set("note", std::string_view("quote \" backslash \\ newline\n"));
  summary.set("diverged_at", std::numeric_limits<double>::infinity());
  summary.set("steps", std::int64_t{8001});  // replaced in place
  summary.write(MPI_COMM_WORLD, file);
  if (rank() != 0) {
    return;
  }
  EXPECT_FALSE(std::filesystem::exists(file.string() + ".tmp"));
  const std::string text = read_text(file);
  EXPECT_EQ(text.substr(0, text.find("steps")),
            "drag_max: 5.579535865872913\none: 1.0\nhuge: "
            "1.0e+20\ntiny: 5.0e-324\n");
  const YAML::Node yaml = YAML::LoadFile(file.string());
  EXPECT_EQ(yaml["drag_max"].as<double>(), drag);
  EXPECT_EQ(yaml["one"].as<double>(), 1.0);
  EXPECT_EQ(yaml["huge"].as<double>(), 1e20);
  EXPECT_EQ(yaml["tiny"].as<double>(), 5e-324);
  EXPECT_EQ(yaml["steps"].as<std::int64_t>(), 8001);
  EXPECT_EQ(yaml["ranks"].as<int>(), 3);
  EXPECT_TRUE(yaml["converged"].as<bool>());
  EXPECT_EQ(yaml["scene"].as<std::string>(), "dfg-2d-2");
  EXPECT_EQ(yaml["note"].as<std::string>(), "quote \" backslash \\ newline\n");
  EXPECT_TRUE(std::isinf(yaml["diverged_at"].as<double>()));
  // Keys in order of first set, "steps" kept in its first place.
  std::vector<std::string> keys;
  for (const auto& entry : yaml) {
    keys.push_back(entry.first.as<std::string>());
  }
  EXPECT_EQ(keys, (std::vector<std::string>{"drag_max", "one", "huge", "tiny", "steps", "ranks",
                                            "converged", "scene", "note", "diverged_at"}));
}

TEST(SummaryWriter, RefusesKeysThatAreNotPlainIdentifiers) {
  SummaryWriter summary;
  EXPECT_THROW(summary.set("bad key", 1.0), common::Error);
  EXPECT_THROW(summary.set("", 1.0), common::Error);
  EXPECT_THROW(summary.set("1st", 1.0), common::Error);
  EXPECT_THROW(summary.set("a:b", 1.0), common::Error);
  EXPECT_NO_THROW(summary.set("fluid.drag_rms", 1.0));
}

TEST(SummaryWriter, FailureToWriteThrowsOnEveryRank) {
  const auto dir = fresh_output_dir("summary_errors");
  SummaryWriter summary;
  summary.set("x", 1.0);
  try {
    summary.write(MPI_COMM_WORLD, dir / "missing" / "summary.yaml");
    ADD_FAILURE() << "expected fsi::common::Error";
  } catch (const common::Error& e) {
    EXPECT_NE(std::string(e.what()).find("summary.yaml.tmp: cannot create file"), std::string::npos)
        << e.what();
  }
}

TEST(AtomicFile, ReplacesTheWholeFile) {
  if (rank() != 0) {
    return;
  }
  const auto file = std::filesystem::temp_directory_path() /
                    ("fsi_atomic_" + std::to_string(::getpid()) + ".txt");
  common::write_file_atomically(file, "a much longer first content\n");
  common::write_file_atomically(file, "short\n");
  EXPECT_EQ(read_text(file), "short\n");
  EXPECT_FALSE(std::filesystem::exists(file.string() + ".tmp"));
  std::filesystem::remove(file);
}

TEST(FormatDoubleExact, ShortestRoundTrip) {
  EXPECT_EQ(common::format_double_exact(0.1), "0.1");
  EXPECT_EQ(common::format_double_exact(1.0 / 3.0), "0.3333333333333333");
  EXPECT_EQ(common::format_double_exact(-0.0), "-0");
  EXPECT_EQ(common::format_double_exact(std::numeric_limits<double>::quiet_NaN()), "nan");
  EXPECT_EQ(std::stod(common::format_double_exact(2.0 / 3.0)), 2.0 / 3.0);
}

}  // namespace
}  // namespace fsi::test
