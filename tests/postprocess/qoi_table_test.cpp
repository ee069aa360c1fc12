// Reading qoi.csv files back and resampling (postprocess/qoi_table.hpp), and the one reader of
// solid-qoi.csv (postprocess/solid_series.hpp): the columns it needs, named in its errors.
#include "fsi/postprocess/qoi_table.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "fsi/common/error.hpp"
#include "fsi/postprocess/solid_series.hpp"

namespace {

std::filesystem::path write(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / "fsi_qoi_table_test";
  std::filesystem::create_directories(dir);
  const auto path = dir / name;
  std::ofstream(path) << text;
  return path;
}

std::string error_of(const std::filesystem::path& file,
                     fsi::postprocess::QoiTable (*reader)(const std::filesystem::path&) =
                         fsi::postprocess::read_qoi_table) {
  try {
    reader(file);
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

TEST(SolidSeries, ReadsTheSolidsColumns) {
  const auto file = write("solid-qoi.csv",
                          "time,tip_x,tip_y,flag_drag,flag_lift,elastic_energy,volume_ratio,j_min,"
                          "j_max\n0,0,0,0,0,0,1,1,1\n0.01,1e-5,-2e-5,3.5,-0.25,1e-7,1,0.99,1.01\n");
  const auto table = fsi::postprocess::read_solid_series(file);
  ASSERT_EQ(table.rows(), 2u);
  EXPECT_TRUE(fsi::postprocess::has_tip(table));
  EXPECT_EQ(table.column("flag_drag")[1], 3.5);
  EXPECT_EQ(table.column("tip_y")[1], -2e-5);
}

TEST(SolidSeries, ASceneWithoutRecordedPointsHasNoTip) {
  const auto file = write("no_tip.csv", "time,flag_drag,flag_lift\n0,1,2\n");
  EXPECT_FALSE(fsi::postprocess::has_tip(fsi::postprocess::read_solid_series(file)));
}

TEST(SolidSeries, ErrorsNameTheFileAndTheMissingColumn) {
  EXPECT_NE(error_of(write("no_force.csv", "time,tip_x,tip_y\n0,0,0\n"),
                     fsi::postprocess::read_solid_series)
                .find("no_force.csv: no column 'flag_drag'"),
            std::string::npos);
  EXPECT_NE(error_of(write("no_rows.csv", "time,flag_drag,flag_lift\n"),
                     fsi::postprocess::read_solid_series)
                .find("no_rows.csv: no rows (expected the solid's series)"),
            std::string::npos);
  EXPECT_NE(error_of("/nonexistent/solid-qoi.csv", fsi::postprocess::read_solid_series)
                .find("cannot open"),
            std::string::npos);
}

}  // namespace
