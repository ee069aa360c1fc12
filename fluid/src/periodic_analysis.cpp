// Period detection and window statistics of shedding signals (see periodic_analysis.hpp), on the
// periodic statistics of fsi::postprocess (periodic_statistics.hpp): its crossings and refined
// ranges, with this analysis's own settledness rule.
#include "fsi/fluid/periodic_analysis.hpp"

#include <algorithm>
#include <cmath>

#include "fsi/common/error.hpp"
#include "fsi/postprocess/periodic_statistics.hpp"

namespace fsi::fluid {
namespace {

/// The crossing must clear 5 % of the period signal's range (step 1).
constexpr double kHysteresis = 0.05;

WindowStatistics window_statistics(std::span<const double> t, std::span<const double> y, double t0,
                                   double t1) {
  const postprocess::SignalRange r = postprocess::window_range(t, y, t0, t1);
  return {.min = r.min,
          .max = r.max,
          .mean = 0.5 * (r.max + r.min),
          .amplitude = 0.5 * (r.max - r.min)};
}

double relative_spread(const std::vector<double>& v) {
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  double mean = 0;
  for (double x : v) mean += x / static_cast<double>(v.size());
  return mean != 0 ? (*hi - *lo) / std::abs(mean) : HUGE_VAL;
}

}  // namespace

PeriodicAnalysis analyse_periodic(std::span<const double> t,
                                  const std::vector<std::span<const double>>& signals,
                                  std::size_t period_signal, int periods, double tolerance) {
  FSI_ASSERT(period_signal < signals.size() && periods >= 1, "periodic analysis arguments");
  const std::span<const double> y = signals[period_signal];
  FSI_ASSERT(y.size() == t.size(), "signal and time sizes");
  PeriodicAnalysis out;
  out.signals.resize(signals.size());
  // 1. Crossings and the window of the last K periods.
  const postprocess::PeriodicSignalStatistics base = postprocess::periodic_signal_statistics(
      t, y, {.tolerance = tolerance, .window_periods = periods, .hysteresis = kHysteresis});
  out.periods_found = base.periods;
  if (!base.valid) {
    out.reason = base.reason;
    return out;
  }
  out.valid = true;
  // 2. Agreement of the last K periods, in length and in half range.
  const std::vector<double>& crossings = base.crossings;
  const std::size_t last = crossings.size() - 1, first = last - static_cast<std::size_t>(periods);
  std::vector<double> lengths, half_ranges;
  for (std::size_t j = first; j < last; ++j) {
    lengths.push_back(crossings[j + 1] - crossings[j]);
    half_ranges.push_back(window_statistics(t, y, crossings[j], crossings[j + 1]).amplitude);
  }
  out.window_start = base.window_start;
  out.window_end = base.window_end;
  out.frequency = base.frequency;
  out.period_spread = periods > 1 ? relative_spread(lengths) : 0.0;
  out.amplitude_spread = periods > 1 ? relative_spread(half_ranges) : 0.0;
  out.settled = out.period_spread <= tolerance && out.amplitude_spread <= tolerance;
  if (!out.settled) {
    out.reason = "the last " + std::to_string(periods) + " periods differ by " +
                 std::to_string(100 * out.period_spread) + " % in length and " +
                 std::to_string(100 * out.amplitude_spread) + " % in amplitude (tolerance " +
                 std::to_string(100 * tolerance) + " %): not settled yet";
  }
  // 3. Statistics of every signal over the window.
  for (std::size_t s = 0; s < signals.size(); ++s) {
    out.signals[s] = window_statistics(t, signals[s], out.window_start, out.window_end);
  }
  return out;
}

}  // namespace fsi::fluid
