// Periodic-state statistics of a coupled run's signals (see coupled_statistics.hpp for the rules).
#include "fsi/fluid/coupled_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <sstream>
#include <vector>

#include "fsi/common/error.hpp"

namespace fsi::fluid {
namespace {

/// Extremum of the parabola through samples i-1, i, i+1 (non-uniform t allowed); the sample itself
/// when i is an end point or the three points are collinear or curve the wrong way.
double refined_extremum(std::span<const double> t, std::span<const double> y, std::size_t i,
                        bool maximum) {
  if (i == 0 || i + 1 >= y.size())
    return y[i];
  const double t0 = t[i - 1], t1 = t[i], t2 = t[i + 1];
  const double d1 = (y[i] - y[i - 1]) / (t1 - t0);
  const double d2 = ((y[i + 1] - y[i]) / (t2 - t1) - d1) / (t2 - t0);
  if (d2 == 0.0 || (maximum && d2 > 0.0) || (!maximum && d2 < 0.0))
    return y[i];
  const double ts = std::clamp(0.5 * (t0 + t1) - d1 / (2.0 * d2), t0, t2);
  const double value = y[i - 1] + d1 * (ts - t0) + d2 * (ts - t0) * (ts - t1);
  return maximum ? std::max(value, y[i]) : std::min(value, y[i]);
}

struct Range {
  double min = 0.0, max = 0.0;
};

/// Refined extrema of the samples with t in [t_begin, t_end].
Range range_between(std::span<const double> t, std::span<const double> y, double t_begin,
                    double t_end) {
  std::size_t i_min = y.size(), i_max = y.size();
  for (std::size_t i = 0; i < y.size(); ++i) {
    if (t[i] < t_begin || t[i] > t_end)
      continue;
    if (i_min == y.size() || y[i] < y[i_min])
      i_min = i;
    if (i_max == y.size() || y[i] > y[i_max])
      i_max = i;
  }
  FSI_ASSERT(i_min < y.size(), "no sample in [" << t_begin << ", " << t_end << "]");
  return {refined_extremum(t, y, i_min, false), refined_extremum(t, y, i_max, true)};
}

/// Upward crossings of `midline`, armed only once the signal has been below midline - gap.
std::vector<double> upward_crossings(std::span<const double> t, std::span<const double> y,
                                     double midline, double gap) {
  std::vector<double> crossings;
  bool armed = false;
  for (std::size_t i = 0; i < y.size(); ++i) {
    if (y[i] < midline - gap)
      armed = true;
    if (armed && i > 0 && y[i - 1] < midline && y[i] >= midline) {
      const double s = (midline - y[i - 1]) / (y[i] - y[i - 1]);
      crossings.push_back(t[i - 1] + s * (t[i] - t[i - 1]));
      armed = false;
    }
  }
  return crossings;
}

double relative_change(double current, double earlier) {
  return std::abs(current - earlier) / std::max(std::abs(current), 1e-300);
}

}  // namespace

PeriodicSignalStatistics periodic_signal_statistics(std::span<const double> t,
                                                    std::span<const double> y,
                                                    const PeriodicSettings& settings) {
  FSI_ASSERT(t.size() == y.size(), "t has " << t.size() << " samples, y " << y.size());
  FSI_ASSERT(settings.window_periods >= 1, "window_periods " << settings.window_periods);
  PeriodicSignalStatistics out;
  if (y.size() < 3) {
    out.reason = "fewer than 3 samples";
    return out;
  }
  for (std::size_t i = 0; i < y.size(); ++i) {
    if (!std::isfinite(y[i])) {
      std::ostringstream os;
      os << "non-finite sample at t = " << t[i];
      out.reason = os.str();
      return out;
    }
  }

  // Step 1: the midline of the last third of the signal, and its upward crossings.
  const double t_last_third = t.back() - (t.back() - t.front()) / 3.0;
  const Range tail = range_between(t, y, t_last_third, t.back());
  const double spread = tail.max - tail.min;
  if (!(spread > 1e-14 * std::max(std::abs(tail.max), std::abs(tail.min)))) {
    out.reason = "the signal is constant over its last third";
    return out;
  }
  const double midline = 0.5 * (tail.max + tail.min);
  const std::vector<double> crossings =
      upward_crossings(t, y, midline, settings.hysteresis * spread);
  out.periods = crossings.empty() ? 0 : static_cast<int>(crossings.size()) - 1;
  if (out.periods < settings.window_periods) {
    std::ostringstream os;
    os << "only " << out.periods << " full period(s) found, " << settings.window_periods
       << " needed: run longer";
    out.reason = os.str();
    return out;
  }

  // Step 2: the amplitude of every full period.
  std::vector<double> amplitude(static_cast<std::size_t>(out.periods));
  for (std::size_t k = 0; k < amplitude.size(); ++k) {
    const Range r = range_between(t, y, crossings[k], crossings[k + 1]);
    amplitude[k] = 0.5 * (r.max - r.min);
  }

  // Step 4: statistics over the last window_periods periods.
  const std::size_t last = crossings.size() - 1;
  out.window_start = crossings[last - static_cast<std::size_t>(settings.window_periods)];
  out.window_end = crossings[last];
  const Range window = range_between(t, y, out.window_start, out.window_end);
  out.mean = 0.5 * (window.max + window.min);
  out.amplitude = 0.5 * (window.max - window.min);
  out.frequency = settings.window_periods / (out.window_end - out.window_start);
  out.valid = true;

  // Step 3: periodic when the last two amplitudes agree with the two before them.
  if (amplitude.size() < 4) {
    std::ostringstream os;
    os << "only " << amplitude.size() << " full period(s): 4 are needed to show a periodic state";
    out.reason = os.str();
    return out;
  }
  const std::size_t n = amplitude.size() - 1;
  out.amplitude_change = std::max(relative_change(amplitude[n], amplitude[n - 2]),
                                  relative_change(amplitude[n - 1], amplitude[n - 3]));
  out.periodic = out.amplitude_change <= settings.tolerance;
  if (!out.periodic) {
    std::ostringstream os;
    os << "the amplitude still changes by " << 100.0 * out.amplitude_change
       << " % between periods (tolerance " << 100.0 * settings.tolerance << " %): run longer";
    out.reason = os.str();
  }
  return out;
}

}  // namespace fsi::fluid
