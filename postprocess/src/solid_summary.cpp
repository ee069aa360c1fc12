// Copying the solid's summary keys into the run's summary (solid_summary.hpp).
#include "fsi/postprocess/solid_summary.hpp"

#include "fsi/common/config_document.hpp"

namespace fsi::postprocess {

void merge_solid_summary(const std::filesystem::path& file, common::SummaryWriter& summary) {
  if (!std::filesystem::exists(file))
    return;
  const auto doc = common::config::Document::from_file(file);
  const common::config::Block root = doc.root("solid-summary");
  for (const char* key :
       {"solid_step_s", "solid_coupling_s", "solid_coupling_points_s", "solid_output_s",
        "solid_wall_time_s", "solid_critical_step", "solid_wave_speed", "solid_min_size",
        "solid_density", "extra_inertia_relaxation", "solid_volume_ratio", "solid_j_min",
        "solid_j_max"}) {
    if (auto v = root.get<double>(key).optional())
      summary.set(key, *v);
  }
  for (const char* key : {"solid_nodes", "solid_cells", "solid_ranks"}) {
    if (auto v = root.get<int>(key).optional())
      summary.set(key, *v);
  }
}

}  // namespace fsi::postprocess
