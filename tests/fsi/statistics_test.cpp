// The periodic-state statistics of coupled runs (fluid/coupled_statistics.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "fsi/fluid/coupled_statistics.hpp"

namespace {

using fsi::fluid::periodic_signal_statistics;

struct Signal {
  std::vector<double> t, y;
};

template <class F>
Signal sample(F f, double t_end, double dt) {
  Signal s;
  for (int i = 0; i * dt <= t_end; ++i) {
    s.t.push_back(i * dt);
    s.y.push_back(f(i * dt));
  }
  return s;
}

constexpr double kPi = std::numbers::pi;

TEST(PeriodicStatistics, SineGivesItsMeanAmplitudeAndFrequency) {
  const double mean = 1.48e-3, amplitude = 34.38e-3, f = 5.3;
  // 377 samples per period, not a divisor of it: extrema fall between samples.
  const Signal s =
      sample([&](double t) { return mean + amplitude * std::sin(2 * kPi * f * t); }, 3.0, 0.0005);
  const auto r = periodic_signal_statistics(s.t, s.y);
  ASSERT_TRUE(r.valid) << r.reason;
  EXPECT_TRUE(r.periodic) << r.reason;
  // The parabola through three samples around an extremum of a sine errs by about
  // (omega dt)^4 / 24 relative, 1e-7 here; crossings by linear interpolation err by (omega dt)^2
  // times the curvature, which cancels between the two crossings of a period to a few 1e-9.
  EXPECT_NEAR(r.amplitude, amplitude, 1e-6 * amplitude);
  EXPECT_NEAR(r.mean, mean, 1e-6 * amplitude);
  EXPECT_NEAR(r.frequency, f, 1e-6 * f);
  EXPECT_NEAR(r.window_end - r.window_start, 2.0 / f, 1e-6 / f);
  EXPECT_GE(r.periods, 14);
  EXPECT_LT(r.amplitude_change, 1e-6);
}

TEST(PeriodicStatistics, GrowingOscillationIsNotPeriodic) {
  // Amplitude grows 5 % per period: the last periods differ by more than 2 % from those before.
  const double f = 10.0;
  const Signal s = sample(
      [&](double t) { return std::exp(0.05 * f * t) * std::sin(2 * kPi * f * t); }, 1.0, 1e-4);
  const auto r = periodic_signal_statistics(s.t, s.y);
  ASSERT_TRUE(r.valid) << r.reason;
  EXPECT_FALSE(r.periodic);
  // Two periods apart the amplitude grows by exp(0.1) - 1 = 10.5 %, relative to the later one
  // 1 - exp(-0.1) = 9.5 %.
  EXPECT_NEAR(r.amplitude_change, 1.0 - std::exp(-0.1), 2e-3);
  EXPECT_NE(r.reason.find("run longer"), std::string::npos) << r.reason;
}

TEST(PeriodicStatistics, SettlingOscillationBecomesPeriodic) {
  // A start-up transient decaying with time constant 0.1 s, then the periodic state.
  const double f = 5.0;
  const Signal s =
      sample([&](double t) { return (1.0 - 0.8 * std::exp(-t / 0.1)) * std::sin(2 * kPi * f * t); },
             4.0, 2e-4);
  const auto r = periodic_signal_statistics(s.t, s.y);
  ASSERT_TRUE(r.valid) << r.reason;
  EXPECT_TRUE(r.periodic) << r.reason;
  EXPECT_NEAR(r.amplitude, 1.0, 1e-6);
  EXPECT_NEAR(r.frequency, f, 1e-6 * f);
}

TEST(PeriodicStatistics, NoiseAtTheMidlineDoesNotSplitPeriods) {
  // 2 % of the range of noise at 50x the frequency would cross the midline several times per
  // period without the hysteresis.
  const double f = 2.0;
  const Signal s = sample(
      [&](double t) { return std::sin(2 * kPi * f * t) + 0.02 * std::sin(2 * kPi * 50 * f * t); },
      5.1, 1e-4);
  const auto r = periodic_signal_statistics(s.t, s.y);
  ASSERT_TRUE(r.valid) << r.reason;
  EXPECT_EQ(r.periods, 9);  // crossings near t = 0.5, 1.0, ..., 5.0: the one at t = 0 is not armed
  EXPECT_NEAR(r.frequency, f, 1e-3 * f);
}

TEST(PeriodicStatistics, TooShortASignalHasNoStatistics) {
  const Signal s = sample([](double t) { return std::sin(2 * kPi * t); }, 1.2, 1e-3);
  const auto r = periodic_signal_statistics(s.t, s.y);
  EXPECT_FALSE(r.valid);
  EXPECT_NE(r.reason.find("run longer"), std::string::npos) << r.reason;
}

TEST(PeriodicStatistics, ConstantAndNonFiniteSignalsAreRefusedWithAReason) {
  const Signal flat = sample([](double) { return 3.0; }, 1.0, 1e-2);
  auto r = periodic_signal_statistics(flat.t, flat.y);
  EXPECT_FALSE(r.valid);
  EXPECT_NE(r.reason.find("constant"), std::string::npos) << r.reason;
  Signal bad = sample([](double t) { return std::sin(20 * t); }, 1.0, 1e-2);
  bad.y[50] = std::nan("");
  r = periodic_signal_statistics(bad.t, bad.y);
  EXPECT_FALSE(r.valid);
  EXPECT_NE(r.reason.find("non-finite"), std::string::npos) << r.reason;
}

}  // namespace
