// Period detection and window statistics of shedding signals (see periodic_analysis.hpp).
#include "fsi/fluid/periodic_analysis.hpp"

#include <algorithm>
#include <cmath>

#include "fsi/common/error.hpp"

namespace fsi::fluid {
namespace {

// Vertex of the parabola through (t[k-1], y[k-1]), (t[k], y[k]), (t[k+1], y[k+1]).
double parabola_vertex(std::span<const double> t, std::span<const double> y, std::size_t k) {
  if (k == 0 || k + 1 >= y.size())
    return y[k];
  if ((y[k] - y[k - 1]) * (y[k + 1] - y[k]) > 0)
    return y[k];  // not a local extremum
  const double h1 = t[k] - t[k - 1], h2 = t[k + 1] - t[k];
  const double d1 = (y[k] - y[k - 1]) / h1, d2 = (y[k + 1] - y[k]) / h2;
  const double curvature = (d2 - d1) / (0.5 * (h1 + h2));  // y''
  if (curvature == 0)
    return y[k];
  const double slope = (d1 * h2 + d2 * h1) / (h1 + h2);  // y' at t[k]
  return y[k] - 0.5 * slope * slope / curvature;
}

WindowStatistics window_statistics(std::span<const double> t, std::span<const double> y, double t0,
                                   double t1) {
  std::size_t kmin = 0, kmax = 0;
  bool any = false;
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (t[k] < t0 || t[k] > t1)
      continue;
    if (!any || y[k] < y[kmin])
      kmin = k;
    if (!any || y[k] > y[kmax])
      kmax = k;
    any = true;
  }
  WindowStatistics s;
  if (!any)
    return s;
  s.min = std::min(y[kmin], parabola_vertex(t, y, kmin));
  s.max = std::max(y[kmax], parabola_vertex(t, y, kmax));
  s.mean = 0.5 * (s.max + s.min);
  s.amplitude = 0.5 * (s.max - s.min);
  return s;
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
  if (t.size() < 8) {
    out.reason = "too few samples";
    return out;
  }
  // 1. Midline and range of the last third; upward crossings with hysteresis.
  const std::size_t tail = t.size() - t.size() / 3;
  const auto [lo, hi] = std::minmax_element(y.begin() + static_cast<std::ptrdiff_t>(tail), y.end());
  const double mid = 0.5 * (*lo + *hi), range = *hi - *lo;
  std::vector<double> crossings;
  bool armed = false;
  for (std::size_t k = 1; k < t.size(); ++k) {
    if (y[k] < mid - 0.05 * range)
      armed = true;
    if (armed && y[k - 1] < mid && y[k] >= mid) {
      const double w = (mid - y[k - 1]) / (y[k] - y[k - 1]);
      crossings.push_back(t[k - 1] + w * (t[k] - t[k - 1]));
      armed = false;
    }
  }
  out.periods_found = crossings.empty() ? 0 : static_cast<int>(crossings.size()) - 1;
  if (range <= 0 || out.periods_found < periods) {
    out.reason = "found " + std::to_string(out.periods_found) + " full periods, need " +
                 std::to_string(periods) + " (run longer)";
    return out;
  }
  out.valid = true;
  // 2. Agreement of the last K periods.
  const std::size_t last = crossings.size() - 1, first = last - static_cast<std::size_t>(periods);
  std::vector<double> lengths, half_ranges;
  for (std::size_t j = first; j < last; ++j) {
    lengths.push_back(crossings[j + 1] - crossings[j]);
    half_ranges.push_back(window_statistics(t, y, crossings[j], crossings[j + 1]).amplitude);
  }
  out.window_start = crossings[first];
  out.window_end = crossings[last];
  out.frequency = periods / (out.window_end - out.window_start);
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
