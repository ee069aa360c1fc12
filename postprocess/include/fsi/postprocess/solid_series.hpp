#pragma once
// solid-qoi.csv: the solid program's time series of a coupled run, in the run directory shared
// with the fluid. Written by the solid's rank 0 (solid/src/coupled_solid_loop.cpp, common's
// QoiWriter); read only here.
//
// Format: comma-separated text, one header row of column names, then one row per recorded solid
// step: step 0 and every output.qoi_every steps, and the last step (a run resumed from a checkpoint
// at step n starts its file at step n + 1). Numbers are the shortest decimal text that reads back
// to the same double; "nan" and "inf" may appear. Columns, in this order (dim = 2 or 3):
//
//   time                           s    the solid's time after the step
//   tip_x, tip_y[, tip_z]          m    displacement of the first recorded point of solid.yaml
//                                       `points:` (absent when it records none)
//   <name>_x, <name>_y[, <name>_z] m    displacement of every further recorded point, by its name
//   flag_drag, flag_lift[, flag_force_z]
//                                  N    the flag's part of the hydrodynamic force on the body,
//                                       -sum f_s + (rho_f / rho_s) sum m a (coupled_series.hpp);
//                                       per unit depth (N/m) in 2D
//   elastic_energy                 J    the solid's stored elastic energy (J/m in 2D)
//   volume_ratio                   -    current over reference volume of the solid
//   j_min, j_max                   -    smallest and largest Jacobian J = det F over the cells
#include <filesystem>

#include "fsi/postprocess/qoi_table.hpp"

namespace fsi::postprocess {

/// @brief The file name inside a coupled run's directory.
inline constexpr const char* kSolidSeriesFile = "solid-qoi.csv";

/// @brief Read a solid-qoi.csv (format above). Throws fsi::common::Error naming the file for a
/// missing file, a malformed row (file:line, read_qoi_table), a missing time, flag_drag or
/// flag_lift column, or a file without rows.
QoiTable read_solid_series(const std::filesystem::path& file);

/// @brief True when the series holds the tip's displacement (tip_x and tip_y).
bool has_tip(const QoiTable& solid_series);

}  // namespace fsi::postprocess
