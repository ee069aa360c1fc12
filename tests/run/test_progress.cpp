// Progress lines with a scripted clock: plain lines every interval, a live bar with '\r'.
#include <gtest/gtest.h>
#include <mpi.h>

#include <sstream>

#include "fsi/common/progress.hpp"

namespace {

using fsi::common::format_duration;
using fsi::common::Progress;

struct ScriptedClock {
  double now = 100.0;
  std::function<double()> function() {
    return [this] { return now; };
  }
};

TEST(Progress, PlainLinesAtTheInterval) {
  ScriptedClock clock;
  std::ostringstream out;
  Progress progress(MPI_COMM_SELF, {.label = "fluid",
                                    .t_start = 0.0,
                                    .t_end = 2.0,
                                    .interval_s = 10.0,
                                    .live = false,
                                    .out = &out,
                                    .clock = clock.function()});
  clock.now = 105.0;
  progress.update(50, 0.25);
  EXPECT_EQ(out.str(), "");  // not yet due
  clock.now = 110.0;
  progress.update(100, 0.5);
  // 25% done in 10 s: 10 steps/s, 30 s to go.
  EXPECT_EQ(out.str(),
            "[fluid]  25.0% t = 0.5 / 2 s | step 100 | 10 steps/s | elapsed 10.0s | "
            "ETA 30.0s\n");
  clock.now = 115.0;
  progress.update(150, 0.75);
  clock.now = 190.0;
  progress.finish(400, 2.0);
  EXPECT_EQ(out.str(),
            "[fluid]  25.0% t = 0.5 / 2 s | step 100 | 10 steps/s | elapsed 10.0s | "
            "ETA 30.0s\n"
            "[fluid] 100.0% t = 2 / 2 s | step 400 | 4.44 steps/s | done in 1m30s\n");
}

TEST(Progress, LiveBarRedrawsInPlaceAndEndsWithANewline) {
  ScriptedClock clock;
  std::ostringstream out;
  Progress progress(MPI_COMM_SELF, {.label = "solid",
                                    .t_start = 1.0,
                                    .t_end = 3.0,
                                    .step_start = 10,
                                    .redraw_s = 0.5,
                                    .live = true,
                                    .out = &out,
                                    .clock = clock.function()});
  clock.now = 101.0;
  progress.update(20, 2.0);
  EXPECT_EQ(out.str(),
            "\r[solid] [############............]  50.0% t = 2 / 3 s | step 20 | 10 "
            "steps/s | elapsed 1.0s | ETA 1.0s");
  clock.now = 101.2;
  progress.update(22, 2.1);  // within redraw_s: nothing
  EXPECT_EQ(out.str().find("step 22"), std::string::npos);
  clock.now = 102.0;
  progress.finish(30, 3.0);
  EXPECT_EQ(out.str().back(), '\n');
  EXPECT_NE(out.str().find("\r[solid] [########################] 100.0% t = 3 / 3 s | step 30 | "
                           "10 steps/s | done in 2.0s"),
            std::string::npos);
}

TEST(Progress, EtaUnknownBeforeAnyProgress) {
  ScriptedClock clock;
  std::ostringstream out;
  const Progress progress(MPI_COMM_SELF,
                          {.t_end = 1.0, .live = false, .out = &out, .clock = clock.function()});
  EXPECT_EQ(progress.line(0, 0.0),
            "[progress]   0.0% t = 0 / 1 s | step 0 | -- steps/s | elapsed 0.0s | ETA --");
}

TEST(Progress, Durations) {
  EXPECT_EQ(format_duration(12.34), "12.3s");
  EXPECT_EQ(format_duration(245.0), "4m05s");
  EXPECT_EQ(format_duration(7380.0), "2h03m");
  EXPECT_EQ(format_duration(-1.0), "--");
}

}  // namespace
