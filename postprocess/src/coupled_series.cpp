// Joining the fluid's and the solid's series of a coupled run (coupled_series.hpp).
#include "fsi/postprocess/coupled_series.hpp"

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "fsi/common/log.hpp"
#include "fsi/postprocess/solid_series.hpp"

namespace fsi::postprocess {
namespace {

/// Append a column to a table being built.
void add_column(QoiTable& table, std::string name, std::vector<double> values) {
  table.names.push_back(std::move(name));
  table.columns.push_back(std::move(values));
}

}  // namespace

QoiTable join_coupled_series(const std::filesystem::path& dir) {
  const QoiTable fluid = read_qoi_table(dir / kFluidSeriesFile);
  QoiTable out;
  out.file = dir / kFluidSeriesFile;  // errors about the joined table name the fluid's series
  std::vector<double> t = fluid.column("time");
  std::vector<double> drag = fluid.column("body_drag"), lift = fluid.column("body_lift");
  std::vector<double> body_drag = drag, body_lift = lift;
  const auto solid_file = dir / kSolidSeriesFile;
  if (!std::filesystem::exists(solid_file)) {
    common::log::warning(
        "no ", solid_file.string(),
        ": the solid wrote its series elsewhere (give both programs the same --output);"
        " drag and lift below are the rigid part's only, no tip displacement");
    add_column(out, "time", t);
    add_column(out, "drag", drag);
    add_column(out, "lift", lift);
  } else {
    // The solid records its last step too, so an ended run's series spans the fluid's; a run
    // still going or stopped holds at least its first row (a resumed one, its first record).
    const QoiTable solid = read_solid_series(solid_file);
    const std::vector<double>& ts = solid.column("time");
    // A run still going may have written the fluid's row of a step before the solid's: keep the
    // fluid's times the solid's series covers, instead of holding the solid's last value.
    std::size_t rows = 0;
    while (rows < t.size() && t[rows] <= ts.back() + 1e-12 * std::abs(ts.back())) ++rows;
    for (auto* column : {&t, &drag, &lift, &body_drag, &body_lift}) column->resize(rows);
    add_column(out, "time", t);
    // The tip columns exist only when the solid names a point (solid.yaml `points:`); a scene
    // without one still gets its forces.
    if (has_tip(solid)) {
      add_column(out, "tip_x", resample(ts, solid.column("tip_x"), t));
      add_column(out, "tip_y", resample(ts, solid.column("tip_y"), t));
    }
    const auto flag_drag = resample(ts, solid.column("flag_drag"), t);
    const auto flag_lift = resample(ts, solid.column("flag_lift"), t);
    for (std::size_t i = 0; i < t.size(); ++i) {
      drag[i] += flag_drag[i];
      lift[i] += flag_lift[i];
    }
    add_column(out, "drag", drag);
    add_column(out, "lift", lift);
    add_column(out, "flag_drag", flag_drag);
    add_column(out, "flag_lift", flag_lift);
  }
  add_column(out, "body_drag", body_drag);
  add_column(out, "body_lift", body_lift);
  return out;
}

}  // namespace fsi::postprocess
