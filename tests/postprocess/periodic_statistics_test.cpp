// The periodic-state statistics of coupled runs (postprocess/periodic_statistics.hpp).
#include "fsi/postprocess/periodic_statistics.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <span>
#include <utility>
#include <vector>

namespace {

using fsi::postprocess::harmonic_signal_statistics;
using fsi::postprocess::periodic_signal_statistics;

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

// Harmonic statistics of forces, over the tip's periods. The tip: uy = 34.38 mm sin(2 pi 5.3 t),
// FSI3's reference. The "lift": FSI3's reference mean and amplitude plus a third harmonic, and two
// tones near 110 and 123 Hz of 45 and 40 N like those the immersed coupling puts into the forces
// (periodic_statistics.hpp), which are not harmonics of 5.3 Hz.
constexpr double kTipFrequency = 5.3;
double tip_y(double t) {
  return 34.38e-3 * std::sin(2 * kPi * kTipFrequency * t);
}
double lift_clean(double t) {
  const double w = 2 * kPi * kTipFrequency;
  return 2.22 + 149.78 * std::sin(w * t + 0.7) + 12.0 * std::sin(3 * w * t + 0.2);
}
double lift_noise(double t) {
  return 45.0 * std::sin(2 * kPi * 110.7 * t) + 40.0 * std::sin(2 * kPi * 123.3 * t + 1.0);
}

/// Max and min of f over [a, b] by dense sampling.
template <class F>
std::pair<double, double> dense_range(F f, double a, double b) {
  double lo = f(a), hi = f(a);
  for (int i = 1; i <= 200000; ++i) {
    const double v = f(a + (b - a) * i / 200000.0);
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  return {lo, hi};
}

/// How far the kept harmonics of `noise` alone reach, over the tip's window: the fit is linear,
/// so fit(clean + noise) = fit(clean) + fit(noise), and fit(clean) is the clean signal itself
/// (it has no content above harmonic 3). The mean and amplitude of the filtered sum can then
/// differ from the clean signal's by at most max |fit(noise)| <= its amplitude + |its mean|,
/// plus the reconstruction grid's error at the extrema (400 points per period: under 0.01 N on
/// 150 N). This bounds the test tolerances below instead of guessing them.
template <class F>
double leak_bound(F noise, std::span<const double> crossings) {
  const Signal n = sample(noise, 2.0, 3e-4);
  const auto r = harmonic_signal_statistics(n.t, n.y, crossings);
  EXPECT_TRUE(r.valid) << r.reason;
  return r.amplitude + std::abs(r.mean) + 0.01;
}

TEST(HarmonicStatistics, ForceNoiseIsRemovedAndThePeriodicPartKept) {
  const Signal tip = sample(tip_y, 2.0, 3e-4);
  const Signal lift = sample([](double t) { return lift_clean(t) + lift_noise(t); }, 2.0, 3e-4);
  const auto base = periodic_signal_statistics(tip.t, tip.y);
  ASSERT_TRUE(base.valid) << base.reason;
  const auto r = harmonic_signal_statistics(lift.t, lift.y, base.crossings);
  ASSERT_TRUE(r.valid) << r.reason;
  EXPECT_TRUE(r.periodic) << r.reason;
  EXPECT_DOUBLE_EQ(r.window_start, base.window_start);
  EXPECT_DOUBLE_EQ(r.window_end, base.window_end);
  const auto [lo, hi] = dense_range(lift_clean, r.window_start, r.window_end);
  const double leak = leak_bound(lift_noise, base.crossings);
  // The two tones of 45 and 40 N leak a few N at most into harmonics 1-10: the filter keeps the
  // periodic part to within 3 % of its amplitude here (the bound is measured, not assumed).
  EXPECT_LT(leak, 0.03 * 149.78);
  EXPECT_NEAR(r.amplitude, 0.5 * (hi - lo), leak);
  EXPECT_NEAR(r.mean, 0.5 * (hi + lo), leak);
  EXPECT_NEAR(r.frequency, kTipFrequency, 1e-3 * kTipFrequency);
  // What was removed is the noise: its rms is sqrt(45^2 + 40^2) / sqrt(2) = 42.6 N, less the
  // little that leaked into the kept harmonics.
  EXPECT_NEAR(r.residual_rms, std::hypot(45.0, 40.0) / std::sqrt(2.0), leak);
  // The control: max and min of the raw samples carry the tones, about 85 N wider.
  EXPECT_GT(r.raw_amplitude, 0.5 * (hi - lo) + 50.0);
}

TEST(HarmonicStatistics, DragAtTwiceTheTipFrequencyReportsItsOwnFrequency) {
  const Signal tip = sample(tip_y, 2.0, 3e-4);
  const double w = 2 * kPi * kTipFrequency;
  const Signal drag =
      sample([&](double t) { return 457.3 + 22.66 * std::sin(2 * w * t + 0.3) + lift_noise(t); },
             2.0, 3e-4);
  const auto base = periodic_signal_statistics(tip.t, tip.y);
  const auto r = harmonic_signal_statistics(drag.t, drag.y, base.crossings);
  ASSERT_TRUE(r.valid) << r.reason;
  const double leak = leak_bound(lift_noise, base.crossings);
  EXPECT_NEAR(r.frequency, 2 * kTipFrequency, 2e-3 * kTipFrequency);
  EXPECT_NEAR(r.mean, 457.3, leak);
  EXPECT_NEAR(r.amplitude, 22.66, leak);
}

TEST(HarmonicStatistics, GrowingForceIsNotPeriodic) {
  const Signal tip = sample(tip_y, 2.0, 3e-4);
  const Signal lift =
      sample([](double t) { return (1.0 + 0.1 * t) * lift_clean(t) + lift_noise(t); }, 2.0, 3e-4);
  const auto base = periodic_signal_statistics(tip.t, tip.y);
  const auto r = harmonic_signal_statistics(lift.t, lift.y, base.crossings);
  ASSERT_TRUE(r.valid) << r.reason;
  // Two periods (0.377 s) later the amplitude is 1 + 0.0377 / 1.18 ~ 3 % larger: over 2 %.
  EXPECT_FALSE(r.periodic);
  EXPECT_GT(r.amplitude_change, 0.02);
  EXPECT_NE(r.reason.find("run longer"), std::string::npos) << r.reason;
}

TEST(HarmonicStatistics, TooFewBasePeriodsGiveNoStatistics) {
  const Signal lift = sample(lift_clean, 2.0, 3e-4);
  const std::vector<double> one_period{0.5, 0.5 + 1 / kTipFrequency};
  const auto r = harmonic_signal_statistics(lift.t, lift.y, one_period);
  EXPECT_FALSE(r.valid);
  EXPECT_NE(r.reason.find("run longer"), std::string::npos) << r.reason;
  const std::vector<double> two_periods{0.5, 0.5 + 1 / kTipFrequency, 0.5 + 2 / kTipFrequency};
  const auto short_run = harmonic_signal_statistics(lift.t, lift.y, two_periods);
  ASSERT_TRUE(short_run.valid) << short_run.reason;
  EXPECT_FALSE(short_run.periodic);  // nothing to compare the window with
}

}  // namespace
