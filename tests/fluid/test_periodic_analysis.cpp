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
  // The same crossings, windows and parabolas: the same figures, to round-off (4 ulp).
  EXPECT_DOUBLE_EQ(a.frequency, 3.0299952936493182);
  EXPECT_DOUBLE_EQ(a.window_start, 4.9483864316839714);
  EXPECT_DOUBLE_EQ(a.window_end, 5.9384869794596771);
  EXPECT_DOUBLE_EQ(a.period_spread, 1.2348397499395019e-06);
  EXPECT_DOUBLE_EQ(a.amplitude_spread, 0.00094424572217766979);
  EXPECT_DOUBLE_EQ(a.signals[1].min, -1.0233961946733712);
  EXPECT_DOUBLE_EQ(a.signals[1].max, 0.99801744871027243);
  EXPECT_DOUBLE_EQ(a.signals[1].mean, -0.012689372981549374);
  EXPECT_DOUBLE_EQ(a.signals[1].amplitude, 1.0107068216918218);
  EXPECT_DOUBLE_EQ(a.signals[2].mean, 3.199999295495644);
  EXPECT_DOUBLE_EQ(a.signals[2].amplitude, 0.01998628525504631);
}

}  // namespace
}  // namespace fsi::fluid
