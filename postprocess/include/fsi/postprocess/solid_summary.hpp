#pragma once
// solid-summary.yaml: the solid program's own summary of a coupled run (its timings, sizes and
// volume record; solid/src/coupled_solid_driver.cpp writes it), copied into the run's summary.yaml
// with the key names unchanged. Read only here.
#include <filesystem>

#include "fsi/common/summary_writer.hpp"

namespace fsi::postprocess {

/// @brief The file name inside a coupled run's directory.
inline constexpr const char* kSolidSummaryFile = "solid-summary.yaml";

/// @brief Copy the solid's summary keys from `file` into `summary`; nothing when the file is absent
/// (the solid wrote elsewhere). Numbers: solid_step_s, solid_coupling_s, solid_coupling_points_s,
/// solid_output_s, solid_wall_time_s (s), solid_critical_step (s), solid_wave_speed (m/s),
/// solid_min_size (m), solid_density (kg/m^3), extra_inertia_relaxation, solid_volume_ratio,
/// solid_j_min, solid_j_max; integers: solid_nodes, solid_cells, solid_ranks. Throws
/// fsi::common::Error (file:line:column) for a malformed file or a value of the wrong type.
void merge_solid_summary(const std::filesystem::path& file, common::SummaryWriter& summary);

}  // namespace fsi::postprocess
