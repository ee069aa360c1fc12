#pragma once
// The periodic statistics of a finished coupled run, from its joined series (qoi.csv): the tip's
// displacement by the Turek-Hron rules, drag and lift from their harmonics of the tip's y
// frequency (coupled_statistics.hpp). Shared by the fluid's end-of-run summary and the
// fsi-statistics tool, which re-analyses a run directory with other settings.
#include <filesystem>
#include <string>

#include "fsi/common/summary_writer.hpp"
#include "fsi/fluid/coupled_fluid_settings.hpp"
#include "fsi/fluid/coupled_qoi_table.hpp"

namespace fsi::fluid {

/// @brief File names inside the run directory (shared by the two programs).
inline constexpr const char* kFluidSeriesFile = "fluid-qoi.csv";
inline constexpr const char* kSolidSeriesFile = "solid-qoi.csv";
inline constexpr const char* kSolidSummaryFile = "solid-summary.yaml";

/// @brief The columns of qoi.csv from a run directory's two series, on the fluid's times: time,
/// tip_x, tip_y (when the solid records a point), drag and lift on the whole body (the rigid
/// part's reaction from the fluid + the flag's force from the solid), flag_drag, flag_lift,
/// body_drag, body_lift. Without solid-qoi.csv (the solid wrote elsewhere) it warns and gives the
/// rigid part's forces only. Works on a run still going or stopped: the rows written so far.
QoiTable join_coupled_series(const std::filesystem::path& run_dir);

struct RunStatistics {
  std::string table;         ///< rows "quantity  this run  reference  error", one per value
  bool all_periodic = true;  ///< every signal found in the series is periodic
};

/// @brief Statistics of the columns tip_x, tip_y, drag and lift of `series` (time in column
/// "time"; absent columns are skipped) into `summary` (<signal>_mean, _amplitude, _frequency,
/// _periodic, _window_start/_end, _error against settings.reference; for drag and lift also
/// _harmonics, _raw_mean, _raw_amplitude, _residual_rms). Warns for signals not periodic.
RunStatistics summarise_run_statistics(const QoiTable& series, const CoupledFluidSettings& settings,
                                       common::SummaryWriter& summary);

}  // namespace fsi::fluid
