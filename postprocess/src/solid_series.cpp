// The one reader of solid-qoi.csv (solid_series.hpp).
#include "fsi/postprocess/solid_series.hpp"

#include "fsi/common/error.hpp"

namespace fsi::postprocess {

QoiTable read_solid_series(const std::filesystem::path& file) {
  QoiTable table = read_qoi_table(file);
  for (const char* name : {"time", "flag_drag", "flag_lift"}) {
    FSI_CHECK(table.has(name), file.string() << ": no column '" << name
                                             << "' (a solid-qoi.csv has time, the recorded points' "
                                                "displacements, flag_drag, flag_lift, ...)");
  }
  // The solid records its first step (or, resumed, its first step after the checkpoint) at once.
  FSI_CHECK(table.rows() >= 1, file.string() << ": no rows (expected the solid's series)");
  return table;
}

bool has_tip(const QoiTable& solid_series) {
  return solid_series.has("tip_x") && solid_series.has("tip_y");
}

}  // namespace fsi::postprocess
