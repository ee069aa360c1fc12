// Reading qoi.csv files back and resampling (postprocess/qoi_table.hpp).
#include "fsi/postprocess/qoi_table.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "fsi/common/error.hpp"

namespace {

std::filesystem::path write(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / "fsi_qoi_table_test";
  std::filesystem::create_directories(dir);
  const auto path = dir / name;
  std::ofstream(path) << text;
  return path;
}

std::string error_of(const std::filesystem::path& file) {
  try {
    fsi::postprocess::read_qoi_table(file);
  } catch (const fsi::common::Error& e) {
    return e.what();
  }
  return "";
}

TEST(QoiTable, ReadsColumnsByName) {
  const auto file = write("good.csv", "time,tip_x,flag_lift\n0,0,nan\n0.5,1.5e-3,-2\n1,inf,3\n");
  const auto table = fsi::postprocess::read_qoi_table(file);
  ASSERT_EQ(table.rows(), 3u);
  EXPECT_EQ(table.column("tip_x")[1], 1.5e-3);
  EXPECT_TRUE(std::isnan(table.column("flag_lift")[0]));
  EXPECT_TRUE(std::isinf(table.column("tip_x")[2]));
  EXPECT_TRUE(table.has("time"));
  EXPECT_FALSE(table.has("drag"));
  try {
    table.column("drag");
    FAIL() << "no error for a missing column";
  } catch (const fsi::common::Error& e) {
    EXPECT_NE(std::string(e.what()).find("no column 'drag' (columns: time, tip_x, flag_lift)"),
              std::string::npos)
        << e.what();
  }
}

TEST(QoiTable, ErrorsNameTheFileLineAndColumn) {
  EXPECT_NE(error_of(write("short.csv", "a,b\n1,2\n3\n")).find("short.csv:3: 1 fields, expected 2"),
            std::string::npos);
  EXPECT_NE(error_of(write("word.csv", "a,b\n1,x2\n")).find("word.csv:2: column 'b' holds 'x2'"),
            std::string::npos);
  EXPECT_NE(error_of(write("empty.csv", "")).find("empty.csv:1: empty file"), std::string::npos);
  EXPECT_NE(error_of("/nonexistent/qoi.csv").find("cannot open"), std::string::npos);
}

TEST(QoiTable, ResampleIsExactForLinearDataAndHoldsTheEnds) {
  const std::vector<double> t{0.0, 0.1, 0.3, 0.6}, y{1.0, 2.0, 4.0, 7.0};  // y = 1 + 10 t
  const std::vector<double> at{-1.0, 0.0, 0.05, 0.3, 0.45, 0.6, 2.0};
  const auto out = fsi::postprocess::resample(t, y, at);
  const std::vector<double> expected{1.0, 1.0, 1.5, 4.0, 5.5, 7.0, 7.0};
  ASSERT_EQ(out.size(), expected.size());
  // Linear interpolation of linear data: exact up to the rounding of s = (a - t_k) / (t_k+1 - t_k).
  for (std::size_t i = 0; i < out.size(); ++i) EXPECT_NEAR(out[i], expected[i], 1e-14) << i;
}

}  // namespace
