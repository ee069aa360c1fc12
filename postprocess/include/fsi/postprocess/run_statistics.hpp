#pragma once
// The periodic statistics of a finished coupled run, from its joined series (qoi.csv): the tip's
// displacement by the Turek-Hron rules, drag and lift from their harmonics of the tip's y
// frequency (periodic_statistics.hpp). Shared by the coupled run's summary (coupled_summary.hpp)
// and the fsi-statistics tool, which re-analyses a run directory with other settings.
#include <string>

#include "fsi/common/summary_writer.hpp"
#include "fsi/postprocess/qoi_table.hpp"
#include "fsi/postprocess/statistics_settings.hpp"

namespace fsi::postprocess {

struct RunStatistics {
  std::string table;         ///< rows "quantity  this run  reference  error", one per value
  bool all_periodic = true;  ///< every signal found in the series is periodic
};

/// @brief Statistics of the columns tip_x, tip_y, drag and lift of `series` (time in column
/// "time"; absent columns are skipped) into `summary` (<signal>_mean, _amplitude, _frequency,
/// _periodic, _window_start/_end, _error against settings.reference; for drag and lift also
/// _harmonics, _raw_mean, _raw_amplitude, _residual_rms). Warns for signals not periodic.
RunStatistics summarise_run_statistics(const QoiTable& series, const StatisticsSettings& settings,
                                       common::SummaryWriter& summary);

}  // namespace fsi::postprocess
