// The one reader of solid-qoi.csv (postprocess/solid_series.hpp): the columns it needs, named in
// its errors.
#include "fsi/postprocess/solid_series.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "fsi/common/error.hpp"

namespace {

std::filesystem::path write(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / "fsi_solid_series_test";
  std::filesystem::create_directories(dir);
  const auto path = dir / name;
  std::ofstream(path) << text;
  return path;
}

std::string error_of(const std::filesystem::path& file) {
  try {
    fsi::postprocess::read_solid_series(file);
  } catch (const fsi::common::Error& e) {
    return e.what();
  }
  return "";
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
  EXPECT_NE(error_of(write("no_force.csv", "time,tip_x,tip_y\n0,0,0\n"))
                .find("no_force.csv: no column 'flag_drag'"),
            std::string::npos);
  EXPECT_NE(error_of(write("no_rows.csv", "time,flag_drag,flag_lift\n"))
                .find("no_rows.csv: no rows (expected the solid's series)"),
            std::string::npos);
  EXPECT_NE(error_of("/nonexistent/solid-qoi.csv").find("cannot open"), std::string::npos);
}

}  // namespace
