#pragma once
// Statistics of a periodic signal over its detected periods, as Turek & Hron define them
// (Turek & Hron 2006; docs/validation.md):
//   mean = (max + min) / 2,  amplitude = (max - min) / 2  over the last full period(s),
//   frequency = 1 / period.
// Periods are detected, never hand-picked, by the periodic statistics of fsi::postprocess
// (periodic_statistics.hpp: upward midline crossings with hysteresis, extrema refined by a
// parabola); this is the solid's view of them.
#include <span>
#include <string>

namespace fsi::solid {

/// @brief Result of periodic_statistics; `valid` is false (and `reason` says why) when fewer than
/// periods + 1 upward crossings were found, or the signal is constant or not finite.
struct PeriodicStatistics {
  bool valid = false;
  double mean = 0.0;
  double amplitude = 0.0;
  double frequency = 0.0;  ///< Hz
  double period = 0.0;     ///< s, averaged over the window
  int periods_found = 0;   ///< upward midline crossings minus one, over the whole signal
  double window_start = 0.0;
  double window_end = 0.0;
  std::string reason;
};

/// @brief Analyse samples y(t) (t increasing) over the last `periods` full periods.
PeriodicStatistics periodic_statistics(std::span<const double> t, std::span<const double> y,
                                       int periods = 1);

}  // namespace fsi::solid
