// Periodic-state statistics of a coupled run's signals (see periodic_statistics.hpp for the rules).
#include "fsi/postprocess/periodic_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <sstream>
#include <utility>
#include <vector>

#include "fsi/common/error.hpp"

namespace fsi::postprocess {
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

using Range = SignalRange;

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

/// The samples' own extrema with t in [t_begin, t_end]: the midline is a level to cross, which
/// the parabola's refinement would only move by a fraction (w dt)^2 / 8 of the amplitude.
Range raw_range(std::span<const double> t, std::span<const double> y, double t_begin,
                double t_end) {
  Range r{HUGE_VAL, -HUGE_VAL};
  for (std::size_t i = 0; i < y.size(); ++i) {
    if (t[i] < t_begin || t[i] > t_end)
      continue;
    r.min = std::min(r.min, y[i]);
    r.max = std::max(r.max, y[i]);
  }
  return r;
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

/// The reason a signal cannot be analysed (empty: it can).
std::string unusable_signal(std::span<const double> t, std::span<const double> y) {
  if (y.size() < 3)
    return "fewer than 3 samples";
  for (std::size_t i = 0; i < y.size(); ++i) {
    if (!std::isfinite(y[i])) {
      std::ostringstream os;
      os << "non-finite sample at t = " << t[i];
      return os.str();
    }
  }
  return {};
}

/// The samples of y on [a, b], with the end values interpolated linearly.
struct Samples {
  std::vector<double> t, y;
};
Samples clip(std::span<const double> t, std::span<const double> y, double a, double b) {
  FSI_ASSERT(t.front() <= a && b <= t.back() && a < b,
             "window [" << a << ", " << b << "] outside the signal [" << t.front() << ", "
                        << t.back() << "]");
  auto value_at = [&](double time) {
    const auto it = std::upper_bound(t.begin(), t.end(), time);
    const std::size_t j =
        std::clamp<std::size_t>(static_cast<std::size_t>(it - t.begin()), 1, t.size() - 1);
    const double s = (time - t[j - 1]) / (t[j] - t[j - 1]);
    return y[j - 1] + s * (y[j] - y[j - 1]);
  };
  Samples out;
  out.t.push_back(a);
  out.y.push_back(value_at(a));
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] > a && t[i] < b) {
      out.t.push_back(t[i]);
      out.y.push_back(y[i]);
    }
  }
  out.t.push_back(b);
  out.y.push_back(value_at(b));
  return out;
}

/// y on [a, b] projected onto 1, cos(w_k tau), sin(w_k tau), w_k = 2 pi k periods / (b - a),
/// tau = t - a, k = 1..K (trapezoidal rule on the samples; the basis is orthogonal over whole
/// periods).
struct HarmonicFit {
  double a = 0.0, omega = 0.0;  ///< window start; angular frequency of harmonic 1
  double constant = 0.0;
  std::vector<double> cosine, sine;  ///< index k - 1

  double operator()(double time) const {
    double value = constant;
    const double tau = time - a;
    for (std::size_t k = 1; k <= cosine.size(); ++k) {
      const double phase = omega * static_cast<double>(k) * tau;
      value += cosine[k - 1] * std::cos(phase) + sine[k - 1] * std::sin(phase);
    }
    return value;
  }
};

HarmonicFit fit_harmonics(const Samples& s, int periods, int harmonics) {
  HarmonicFit fit;
  fit.a = s.t.front();
  const double length = s.t.back() - fit.a;
  fit.omega = 2.0 * std::numbers::pi * periods / length;
  fit.cosine.assign(static_cast<std::size_t>(harmonics), 0.0);
  fit.sine.assign(static_cast<std::size_t>(harmonics), 0.0);
  for (std::size_t i = 0; i + 1 < s.t.size(); ++i) {
    const double half_dt = 0.5 * (s.t[i + 1] - s.t[i]);
    fit.constant += half_dt * (s.y[i] + s.y[i + 1]);
    for (std::size_t k = 1; k <= fit.cosine.size(); ++k) {
      const double w = fit.omega * static_cast<double>(k);
      const double p0 = w * (s.t[i] - fit.a), p1 = w * (s.t[i + 1] - fit.a);
      fit.cosine[k - 1] += half_dt * (s.y[i] * std::cos(p0) + s.y[i + 1] * std::cos(p1));
      fit.sine[k - 1] += half_dt * (s.y[i] * std::sin(p0) + s.y[i + 1] * std::sin(p1));
    }
  }
  fit.constant /= length;
  for (std::size_t k = 0; k < fit.cosine.size(); ++k) {
    fit.cosine[k] *= 2.0 / length;
    fit.sine[k] *= 2.0 / length;
  }
  return fit;
}

/// Max and min of the reconstruction on an even grid of `points` over [a, b].
Range reconstructed_range(const HarmonicFit& fit, double a, double b, int points) {
  Range r{fit(a), fit(a)};
  for (int i = 1; i < points; ++i) {
    const double value = fit(a + (b - a) * i / (points - 1));
    r.min = std::min(r.min, value);
    r.max = std::max(r.max, value);
  }
  return r;
}

}  // namespace

SignalRange window_range(std::span<const double> t, std::span<const double> y, double t_begin,
                         double t_end) {
  FSI_ASSERT(t.size() == y.size(), "t has " << t.size() << " samples, y " << y.size());
  return range_between(t, y, t_begin, t_end);
}

PeriodicSignalStatistics periodic_signal_statistics(std::span<const double> t,
                                                    std::span<const double> y,
                                                    const PeriodicSettings& settings) {
  FSI_ASSERT(t.size() == y.size(), "t has " << t.size() << " samples, y " << y.size());
  FSI_ASSERT(settings.window_periods >= 1, "window_periods " << settings.window_periods);
  FSI_ASSERT(settings.midline_fraction > 0.0 && settings.midline_fraction <= 1.0,
             "midline_fraction " << settings.midline_fraction);
  PeriodicSignalStatistics out;
  out.reason = unusable_signal(t, y);
  if (!out.reason.empty())
    return out;

  // Step 1: the midline of the signal's tail (its last third by default), and its upward crossings.
  const double t_tail = t.back() - settings.midline_fraction * (t.back() - t.front());
  const Range tail = raw_range(t, y, t_tail, t.back());
  const double spread = tail.max - tail.min;
  if (!(spread > 1e-14 * std::max(std::abs(tail.max), std::abs(tail.min)))) {
    out.reason = "the signal is constant over the part of it its midline is taken from";
    return out;
  }
  const double midline = 0.5 * (tail.max + tail.min);
  const std::vector<double> crossings =
      upward_crossings(t, y, midline, settings.hysteresis * spread);
  out.periods = crossings.empty() ? 0 : static_cast<int>(crossings.size()) - 1;
  out.crossings = crossings;
  if (out.periods < settings.window_periods) {
    std::ostringstream os;
    os << "found " << out.periods << " full period(s), need " << settings.window_periods
       << ": run longer";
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

PeriodicSignalStatistics harmonic_signal_statistics(std::span<const double> t,
                                                    std::span<const double> y,
                                                    std::span<const double> base_crossings,
                                                    const HarmonicSettings& settings) {
  FSI_ASSERT(t.size() == y.size(), "t has " << t.size() << " samples, y " << y.size());
  FSI_ASSERT(
      settings.window_periods >= 1 && settings.harmonics >= 1 && settings.samples_per_period >= 4,
      "window_periods " << settings.window_periods << ", harmonics " << settings.harmonics
                        << ", samples_per_period " << settings.samples_per_period);
  PeriodicSignalStatistics out;
  out.reason = unusable_signal(t, y);
  if (!out.reason.empty())
    return out;
  const std::size_t window = static_cast<std::size_t>(settings.window_periods);
  out.crossings.assign(base_crossings.begin(), base_crossings.end());
  out.periods = base_crossings.empty() ? 0 : static_cast<int>(base_crossings.size()) - 1;
  if (base_crossings.size() < window + 1) {
    std::ostringstream os;
    os << "the base signal has " << out.periods << " full period(s), " << window
       << " needed: run longer";
    out.reason = os.str();
    return out;
  }
  const std::size_t last = base_crossings.size() - 1;
  out.window_start = base_crossings[last - window];
  out.window_end = base_crossings[last];

  // Max and min on an even grid fine enough for the highest harmonic kept (40 points per period).
  const int points_per_period = std::max(settings.samples_per_period, 40 * settings.harmonics);
  struct Analysis {
    Samples samples;
    HarmonicFit fit;
    Range range;
  };
  auto analyse = [&](double a, double b) {
    Analysis r;
    r.samples = clip(t, y, a, b);
    r.fit = fit_harmonics(r.samples, settings.window_periods, settings.harmonics);
    r.range = reconstructed_range(r.fit, a, b, points_per_period * settings.window_periods + 1);
    return r;
  };
  const Analysis last_window = analyse(out.window_start, out.window_end);
  const HarmonicFit& fit = last_window.fit;
  out.mean = 0.5 * (last_window.range.max + last_window.range.min);
  out.amplitude = 0.5 * (last_window.range.max - last_window.range.min);
  std::size_t strongest = 1;
  for (std::size_t k = 1; k <= fit.cosine.size(); ++k) {
    if (std::hypot(fit.cosine[k - 1], fit.sine[k - 1]) >
        std::hypot(fit.cosine[strongest - 1], fit.sine[strongest - 1]))
      strongest = k;
  }
  out.frequency = static_cast<double>(strongest) * settings.window_periods /
                  (out.window_end - out.window_start);
  const Samples& s = last_window.samples;
  double square = 0.0;
  for (std::size_t i = 0; i + 1 < s.t.size(); ++i) {
    const double r0 = s.y[i] - fit(s.t[i]), r1 = s.y[i + 1] - fit(s.t[i + 1]);
    square += 0.5 * (s.t[i + 1] - s.t[i]) * (r0 * r0 + r1 * r1);
  }
  out.residual_rms = std::sqrt(square / (out.window_end - out.window_start));
  const Range raw = range_between(t, y, out.window_start, out.window_end);
  out.raw_mean = 0.5 * (raw.max + raw.min);
  out.raw_amplitude = 0.5 * (raw.max - raw.min);
  out.valid = true;

  if (base_crossings.size() < 2 * window + 1) {
    std::ostringstream os;
    os << "the base signal has " << out.periods << " full period(s): " << 2 * window
       << " are needed to compare two windows";
    out.reason = os.str();
    return out;
  }
  const Range earlier =
      analyse(base_crossings[last - 2 * window], base_crossings[last - window]).range;
  out.amplitude_change = relative_change(out.amplitude, 0.5 * (earlier.max - earlier.min));
  out.periodic = out.amplitude_change <= settings.tolerance;
  if (!out.periodic) {
    std::ostringstream os;
    os << "the amplitude of its first " << settings.harmonics << " harmonics changes by "
       << 100.0 * out.amplitude_change << " % from the window before (tolerance "
       << 100.0 * settings.tolerance << " %): run longer";
    out.reason = os.str();
  }
  return out;
}

}  // namespace fsi::postprocess
