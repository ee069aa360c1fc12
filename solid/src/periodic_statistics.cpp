// The solid's periodic statistics (periodic_statistics.hpp), by the periodic statistics of
// fsi::postprocess.
#include "fsi/solid/periodic_statistics.hpp"

#include "fsi/common/error.hpp"
#include "fsi/postprocess/periodic_statistics.hpp"

namespace fsi::solid {

PeriodicStatistics periodic_statistics(std::span<const double> t, std::span<const double> y,
                                       int periods) {
  FSI_ASSERT(t.size() == y.size(), "sizes " << t.size() << ", " << y.size());
  FSI_ASSERT(periods >= 1, "periods " << periods);
  // A crossing must clear 12.5 % of the range below the midline: ripples of a dynamic solid's tip
  // near the midline can be steeper than the oscillation itself. The midline comes from the
  // record's second half: a solid started from rest takes few periods to settle, and the stored
  // regression runs (tests/solid/data/regression.yaml) are short records taken so.
  const postprocess::PeriodicSignalStatistics s = postprocess::periodic_signal_statistics(
      t, y, {.window_periods = periods, .hysteresis = 0.125, .midline_fraction = 0.5});
  PeriodicStatistics out;
  out.valid = s.valid;
  out.reason = s.reason;
  out.periods_found = s.periods;
  if (!s.valid)
    return out;
  out.mean = s.mean;
  out.amplitude = s.amplitude;
  out.frequency = s.frequency;
  out.period = (s.window_end - s.window_start) / periods;
  out.window_start = s.window_start;
  out.window_end = s.window_end;
  return out;
}

}  // namespace fsi::solid
