// Periodic statistics as Turek-Hron define them (mean = (max+min)/2, amplitude = (max-min)/2,
// frequency = 1/period) over detected periods, on signals whose answer is known.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "fsi/solid/periodic_statistics.hpp"

namespace fsi::solid {
namespace {

struct Signal {
  std::vector<double> t, y;
};

/// y = m + a cos(w t) + 0.3 a cos(2 w t + 0.7) after a decaying start-up transient.
Signal make_signal(double m, double a, double f, double dt, double t_end) {
  Signal s;
  const double w = 2 * M_PI * f;
  for (double t = 0; t <= t_end; t += dt) {
    s.t.push_back(t);
    s.y.push_back(m + a * std::cos(w * t) + 0.3 * a * std::cos(2 * w * t + 0.7) +
                  2 * a * std::exp(-3 * t));
  }
  return s;
}

/// Exact max and min of the periodic part over a period, on a very fine grid.
std::pair<double, double> exact_extrema(double m, double a, double f) {
  double lo = 1e300, hi = -1e300;
  for (int i = 0; i < 2000000; ++i) {
    const double phase = 2 * M_PI * i / 2000000.0;
    const double y = m + a * std::cos(phase) + 0.3 * a * std::cos(2 * phase + 0.7);
    lo = std::min(lo, y);
    hi = std::max(hi, y);
  }
  (void)f;
  return {lo, hi};
}

TEST(SolidPeriodicStatistics, RecoversMeanAmplitudeAndFrequency) {
  const double m = -0.0636, a = 0.065, f = 1.0995, dt = 0.005;
  const Signal s = make_signal(m, a, f, dt, 10.0);
  const auto [lo, hi] = exact_extrema(m, a, f);
  for (const int periods : {1, 3}) {
    const PeriodicStatistics st = periodic_statistics(s.t, s.y, periods);
    ASSERT_TRUE(st.valid) << st.reason;
    EXPECT_GE(st.periods_found, 9);
    // Linear interpolation of a crossing errs by ~ dt^2 |y''/y'| / 8 ~ 2e-5 s, which differs
    // between the two ends of the window with the sampling phase: 1e-4 of the period is safe.
    EXPECT_NEAR(st.frequency, f, 1e-4 * f);
    // Parabolic refinement of the extremes: error O((w dt)^4) a ~ 1e-6 a.
    EXPECT_NEAR(st.mean, 0.5 * (hi + lo), 1e-5 * a);
    EXPECT_NEAR(st.amplitude, 0.5 * (hi - lo), 1e-5 * a);
    EXPECT_NEAR(st.window_end - st.window_start, periods / f, 1e-4);
  }
}

TEST(SolidPeriodicStatistics, SaysWhenTheRecordIsTooShort) {
  const Signal s = make_signal(0.0, 1.0, 1.0, 0.01, 1.5);
  const PeriodicStatistics st = periodic_statistics(s.t, s.y, 2);
  EXPECT_FALSE(st.valid);
  EXPECT_NE(st.reason.find("need 2"), std::string::npos) << st.reason;
  const std::vector<double> t{0, 1, 2, 3, 4, 5, 6, 7, 8, 9}, flat(10, 3.0);
  EXPECT_FALSE(periodic_statistics(t, flat, 1).valid);
}

TEST(SolidPeriodicStatistics, RipplesNearTheMidlineAreNotPeriods) {
  // A square-ish wave with a 60 Hz ripple steep enough to cross the midline several times.
  Signal s;
  for (double t = 0; t <= 8.0; t += 0.001) {
    s.t.push_back(t);
    s.y.push_back(std::tanh(5 * std::sin(2 * M_PI * t)) + 0.1 * std::sin(2 * M_PI * 60 * t));
  }
  const PeriodicStatistics st = periodic_statistics(s.t, s.y, 2);
  ASSERT_TRUE(st.valid) << st.reason;
  EXPECT_NEAR(st.frequency, 1.0, 2e-3);
  EXPECT_LE(st.periods_found, 8);
}

}  // namespace
}  // namespace fsi::solid
