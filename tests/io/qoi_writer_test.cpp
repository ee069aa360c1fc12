// qoi.csv: header, exact shortest round-trip numbers, flush per row, refusals.
#include "fsi/common/qoi_writer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "fsi/common/error.hpp"
#include "io_test_utils.hpp"

namespace fsi::test {
namespace {

using common::QoiWriter;

int rank() {
  return common::comm_rank(MPI_COMM_WORLD);
}

TEST(QoiWriter, WritesHeaderAndExactRowsFlushedEachRow) {
  const auto file = fresh_output_dir("qoi") / "qoi.csv";
  QoiWriter qoi(MPI_COMM_WORLD, file, {"time", "drag", "lift"});
  qoi.write_row({0.0, 1.5, -2.0});
  // Read while the writer is open: each row is flushed.
  if (rank() == 0) {
    EXPECT_EQ(read_text(file), "time,drag,lift\n0,1.5,-2\n");
  }
  qoi.write_row({0.1 + 0.2, 1e-300, -std::numeric_limits<double>::infinity()});
  if (rank() == 0) {
    EXPECT_EQ(read_text(file), "time,drag,lift\n0,1.5,-2\n0.30000000000000004,1e-300,-inf\n");
  } else {
    EXPECT_FALSE(std::filesystem::exists(file.string() + ".rank" + std::to_string(rank())));
  }
}

TEST(QoiWriter, RefusesBadColumnsOnEveryRank) {
  const auto dir = fresh_output_dir("qoi_errors");
  EXPECT_THROW(QoiWriter(MPI_COMM_WORLD, dir / "a.csv", {"time", "time"}), common::Error);
  EXPECT_THROW(QoiWriter(MPI_COMM_WORLD, dir / "b.csv", {"time", "drag,lift"}), common::Error);
  EXPECT_THROW(QoiWriter(MPI_COMM_WORLD, dir / "c.csv", {}), common::Error);
  try {
    QoiWriter(MPI_COMM_WORLD, dir / "missing" / "qoi.csv", {"time"});
    ADD_FAILURE() << "expected fsi::common::Error";
  } catch (const common::Error& e) {
    EXPECT_NE(std::string(e.what()).find("missing/qoi.csv: cannot create file"), std::string::npos)
        << e.what();
  }
}

TEST(QoiWriter, RefusesARowOfTheWrongSize) {
  QoiWriter qoi(MPI_COMM_WORLD, fresh_output_dir("qoi_row") / "qoi.csv", {"time", "drag"});
  try {
    qoi.write_row({1.0});
    ADD_FAILURE() << "expected fsi::common::Error";
  } catch (const common::Error& e) {
    EXPECT_NE(std::string(e.what()).find("row of 1 values, expected one per column (2)"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace fsi::test
