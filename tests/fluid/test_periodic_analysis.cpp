// The fluid's shedding analysis (periodic_analysis.hpp) on fsi::postprocess's periodic statistics
// gives what its own implementation gave before the two were made one: the reference figures
// below were printed by analyse_periodic at commit 34943b1 on the same signal.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "fsi/fluid/periodic_analysis.hpp"

namespace fsi::fluid {
namespace {

TEST(FluidPeriodicAnalysis, SheddingSignalGivesTheFiguresOfTheEarlierImplementation) {
  // Lift at f with a second harmonic, drag at 2 f, after a start-up that grows over ~1 s.
  const double f = 3.03, dt = 2e-3, pi = std::numbers::pi;
  std::vector<double> t, lift, drag;
  for (int i = 0; i <= 3000; ++i) {
    const double s = dt * i, grow = 1.0 - std::exp(-s / 0.8);
    t.push_back(s);
    lift.push_back(0.01 +
                   grow * (std::sin(2 * pi * f * s) + 0.08 * std::sin(4 * pi * f * s + 0.3)));
    drag.push_back(3.2 + grow * 0.02 * std::sin(4 * pi * f * s + 1.1));
  }
  const PeriodicAnalysis a = analyse_periodic(t, {t, lift, drag}, 1, 3, 0.005);
  ASSERT_TRUE(a.valid) << a.reason;
  EXPECT_TRUE(a.settled) << a.reason;
  EXPECT_EQ(a.periods_found, 17);
  // The extrema and what follows from them: the same samples and the same parabola, to round-off.
  EXPECT_DOUBLE_EQ(a.signals[1].min, -1.0233961946733712);
  EXPECT_DOUBLE_EQ(a.signals[1].max, 0.99801744871027243);
  EXPECT_DOUBLE_EQ(a.signals[1].amplitude, 1.0107068216918218);
  EXPECT_DOUBLE_EQ(a.signals[2].mean, 3.199999295495644);
  EXPECT_DOUBLE_EQ(a.signals[2].amplitude, 0.01998628525504631);
  EXPECT_DOUBLE_EQ(a.amplitude_spread, 0.00094424572217766979);
  // The midline now comes from the refined extrema of the last third of the record in time (the
  // earlier one: raw samples, last third by count). It moves by at most the parabola's correction,
  // (w dt)^2 / 8 of the amplitude ~ 2e-4, so the crossings move by at most that over the slope
  // (2 pi f ~ 19 per s): 1e-5 s. Both ends of the window move alike, the frequency by far less.
  EXPECT_NEAR(a.window_start, 4.9483864316839714, 1e-5);
  EXPECT_NEAR(a.window_end, 5.9384869794596771, 1e-5);
  EXPECT_NEAR(a.frequency, 3.0299952936493182, 1e-8 * f);
  EXPECT_NEAR(a.period_spread, 1.2348397499395019e-06, 1e-8);
}

}  // namespace
}  // namespace fsi::fluid
