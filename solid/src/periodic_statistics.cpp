#include "fsi/solid/periodic_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "fsi/common/error.hpp"

namespace fsi::solid {
namespace {

/// Extreme value of the parabola through three samples around sample i (the sample value itself
/// when the parabola is degenerate or its vertex falls outside the three samples).
double refine_extremum(std::span<const double> t, std::span<const double> y, std::size_t i) {
  if (i == 0 || i + 1 >= y.size()) {
    return y[i];
  }
  const double t0 = t[i - 1] - t[i], t2 = t[i + 1] - t[i];
  const double y0 = y[i - 1] - y[i], y2 = y[i + 1] - y[i];
  // y(s) - y_i = b s + c s^2 through (t0, y0) and (t2, y2).
  const double det = t0 * t2 * (t2 - t0);
  if (det == 0.0) {
    return y[i];
  }
  const double c = (y2 * t0 - y0 * t2) / det;
  const double b = (y0 * t2 * t2 - y2 * t0 * t0) / det;
  if (c == 0.0) {
    return y[i];
  }
  const double s = -b / (2.0 * c);
  if (s < t0 || s > t2) {
    return y[i];
  }
  return y[i] + b * s + c * s * s;
}

}  // namespace

PeriodicStatistics periodic_statistics(std::span<const double> t, std::span<const double> y,
                                       int periods) {
  FSI_ASSERT(t.size() == y.size(), "sizes " << t.size() << ", " << y.size());
  FSI_ASSERT(periods >= 1, "periods " << periods);
  PeriodicStatistics out;
  const std::size_t n = y.size();
  if (n < 8) {
    out.reason = "fewer than 8 samples";
    return out;
  }
  // Midline and half-range of the second half of the record (past the start-up transient).
  const auto [lo_it, hi_it] = std::minmax_element(y.begin() + n / 2, y.end());
  const double midline = 0.5 * (*lo_it + *hi_it);
  const double half_range = 0.5 * (*hi_it - *lo_it);
  if (!(half_range > 0.0)) {
    out.reason = "the signal is constant over its second half";
    return out;
  }
  // Upward midline crossings with hysteresis (a Schmitt trigger at +-25 % of the half-range), so
  // that ripples near the midline do not count as periods.
  const double arm_below = midline - 0.25 * half_range;
  std::vector<double> crossings;
  bool armed = false;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    if (y[i] < arm_below) {
      armed = true;
    }
    if (armed && y[i] < midline && y[i + 1] >= midline) {
      const double s = (midline - y[i]) / (y[i + 1] - y[i]);
      crossings.push_back(t[i] + s * (t[i + 1] - t[i]));
      armed = false;
    }
  }
  out.periods_found = std::max(0, static_cast<int>(crossings.size()) - 1);
  if (out.periods_found < periods) {
    out.reason = "found " + std::to_string(out.periods_found) + " full period(s), need " +
                 std::to_string(periods) + ": run longer";
    return out;
  }
  out.window_end = crossings.back();
  out.window_start = crossings[crossings.size() - 1 - periods];
  out.period = (out.window_end - out.window_start) / periods;
  out.frequency = 1.0 / out.period;
  // Extremes over the window, refined between samples.
  std::size_t i_max = n, i_min = n;
  for (std::size_t i = 0; i < n; ++i) {
    if (t[i] < out.window_start || t[i] > out.window_end) {
      continue;
    }
    if (i_max == n || y[i] > y[i_max]) {
      i_max = i;
    }
    if (i_min == n || y[i] < y[i_min]) {
      i_min = i;
    }
  }
  const double y_max = refine_extremum(t, y, i_max);
  const double y_min = refine_extremum(t, y, i_min);
  out.mean = 0.5 * (y_max + y_min);
  out.amplitude = 0.5 * (y_max - y_min);
  out.valid = true;
  return out;
}

}  // namespace fsi::solid
