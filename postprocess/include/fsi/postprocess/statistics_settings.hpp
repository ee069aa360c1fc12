#pragma once
// How a coupled run's periodic statistics are taken (run_statistics.hpp): three keys of the
// fluid.yaml `coupling:` block, read here for both their readers, the fluid program (at the end of
// a run) and fsi-statistics (re-analysing a run directory's fluid.config.resolved.yaml).
//
//   coupling:
//     periodic_tolerance: 0.02   # relative agreement of period amplitudes for a periodic state
//     force_harmonics: 10        # drag and lift from their first N harmonics of the tip's y
//                                # frequency (0: max and min of the raw signal)
//     reference: {tip_y_amplitude: 34.38e-3, ...}   # summary keys: printed beside the results
#include <map>
#include <string>

#include "fsi/common/config_block.hpp"

namespace fsi::postprocess {

/// @brief The statistics' settings (the keys above, documented where they are read).
struct StatisticsSettings {
  /// Relative agreement of the last two periods' amplitudes with the two before, for the state to
  /// count as periodic (periodic_statistics.hpp); filtered forces compare their amplitude over the
  /// tip's window with the window before.
  double periodic_tolerance = 0.02;
  /// Drag and lift statistics from their first N harmonics of the tip's y frequency over the tip's
  /// periodic window (0: from the raw signal like the displacement).
  int force_harmonics = 10;
  /// Reference values (summary key -> value) printed beside the results; `<key>_error` in summary.
  std::map<std::string, double> reference;
};

/// @brief Read periodic_tolerance, force_harmonics and reference from a `coupling:` block; the
/// block's other keys are left to its owner. Errors name file:line:column and the key path.
StatisticsSettings read_statistics_settings(common::config::Block coupling);

}  // namespace fsi::postprocess
