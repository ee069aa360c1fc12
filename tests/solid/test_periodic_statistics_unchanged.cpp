// The solid's periodic statistics (periodic_statistics.hpp) on fsi::postprocess's periodic
// statistics give what its own implementation gave before the two were made one: the reference
// figures below were printed by periodic_statistics at commit 34943b1 on the same signal.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "fsi/solid/periodic_statistics.hpp"

namespace fsi::solid {
namespace {

TEST(SolidPeriodicStatistics, TipSignalGivesTheFiguresOfTheEarlierImplementation) {
  // A tip oscillation at 1.0995 Hz with a second harmonic and a decaying start-up transient.
  const double f = 1.0995, pi = std::numbers::pi;
  std::vector<double> t, tip;
  for (int i = 0; i <= 2000; ++i) {
    const double s = 5e-3 * i;
    t.push_back(s);
    tip.push_back(-0.0636 + 0.065 * std::cos(2 * pi * f * s) +
                  0.0195 * std::cos(4 * pi * f * s + 0.7) + 0.13 * std::exp(-3 * s));
  }
  const PeriodicStatistics st = periodic_statistics(t, tip, 2);
  ASSERT_TRUE(st.valid) << st.reason;
  EXPECT_EQ(st.periods_found, 10);
  // The same crossings, window and parabolas: the same figures, to round-off (4 ulp).
  EXPECT_DOUBLE_EQ(st.frequency, 1.099499742794896);
  EXPECT_DOUBLE_EQ(st.window_start, 7.9975211808953528);
  EXPECT_DOUBLE_EQ(st.window_end, 9.8165302467056446);
  EXPECT_DOUBLE_EQ(st.mean, -0.052405345624373184);
  EXPECT_DOUBLE_EQ(st.amplitude, 0.071145619802903182);
}

}  // namespace
}  // namespace fsi::solid
