// The time-step agreement between the two programs (fluid/ and solid/coupled_time_step.hpp): rank
// 0 plays the fluid, rank 1 the solid, each through its own program's implementation, as in an
// MPMD job where both share MPI_COMM_WORLD.
#include <gtest/gtest.h>
#include <mpi.h>

#include <optional>
#include <string>

#include "fsi/common/error.hpp"
#include "fsi/fluid/coupled_time_step.hpp"
#include "fsi/solid/coupled_time_step.hpp"

namespace {

using fsi::coupler::TransportKind;

struct Outcome {
  double dt = 0.0;
  bool fixed = false;
  std::string error;
};

/// Each rank proposes (stable, safety, fixed) of its program: rank 0 `fluid`, rank 1 `solid`.
Outcome agree(double fluid_stable, std::optional<double> fluid_fixed, double solid_stable,
              std::optional<double> solid_fixed, bool check = true) {
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  Outcome out;
  try {
    if (rank == 0) {
      const fsi::fluid::TimeStepProposal p{fluid_stable, 0.8, fluid_fixed, "convective limit"};
      const auto r = fsi::fluid::agree_time_step(p, TransportKind::mpmd, check);
      out.dt = r.dt;
      out.fixed = r.fixed;
    } else {
      const fsi::solid::TimeStepProposal p{solid_stable, 0.5, solid_fixed, "h/c"};
      const auto r = fsi::solid::agree_time_step(p, TransportKind::mpmd, check);
      out.dt = r.dt;
      out.fixed = r.fixed;
    }
  } catch (const fsi::common::Error& e) {
    out.error = e.what();
  }
  return out;
}

class TimeStepAgreement : public testing::Test {
 protected:
  void SetUp() override {
    int size = 0;
    MPI_Comm_size(MPI_COMM_WORLD, &size);
    if (size != 2)
      GTEST_SKIP() << "needs exactly 2 ranks (fluid and solid)";
  }
};

TEST_F(TimeStepAgreement, AutomaticStepIsTheSmallerSafeProposal) {
  // fluid 0.8 * 1e-3, solid 0.5 * 4e-5 = 2e-5: the solid sets it, on both ranks alike.
  const Outcome o = agree(1e-3, std::nullopt, 4e-5, std::nullopt);
  EXPECT_EQ(o.error, "");
  EXPECT_EQ(o.dt, 0.5 * 4e-5);
  EXPECT_FALSE(o.fixed);
}

TEST_F(TimeStepAgreement, OneProgramsFixedStepIsUsedByBoth) {
  const Outcome o = agree(1e-3, std::nullopt, 4e-5, 3e-5);
  EXPECT_EQ(o.error, "");
  EXPECT_EQ(o.dt, 3e-5);
  EXPECT_TRUE(o.fixed);
}

TEST_F(TimeStepAgreement, DifferentFixedStepsStopBothPrograms) {
  const Outcome o = agree(1e-3, 1e-5, 4e-5, 2e-5);
  EXPECT_NE(o.error.find("prescribe different steps (1e-05 s and 2e-05 s)"), std::string::npos)
      << o.error;
}

TEST_F(TimeStepAgreement, FixedStepAboveTheCriticalStepIsRefusedUnlessUnchecked) {
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  const Outcome o = agree(1e-3, 1e-4, 4e-5, std::nullopt);
  EXPECT_NE(o.error.find("time.dt = 0.0001 s is above the stable step 4e-05 s"), std::string::npos)
      << o.error;
  // The solid's rank knows why (its own limit), the fluid's says it is the partner's.
  EXPECT_NE(o.error.find(rank == 1 ? "this program (h/c)" : "the partner program"),
            std::string::npos)
      << o.error;
  const Outcome unchecked = agree(1e-3, 1e-4, 4e-5, std::nullopt, /*check=*/false);
  EXPECT_EQ(unchecked.error, "");
  EXPECT_EQ(unchecked.dt, 1e-4);
}

TEST(TimeStepAgreementWithoutSharedWorld, NeedsAFixedStep) {
  const fsi::fluid::TimeStepProposal p{1e-3, 0.8, std::nullopt, "convective limit"};
  try {
    fsi::fluid::agree_time_step(p, TransportKind::socket, true);
    FAIL() << "no error";
  } catch (const fsi::common::Error& e) {
    EXPECT_NE(std::string(e.what()).find("give the same time.dt to both programs"),
              std::string::npos)
        << e.what();
  }
  const fsi::solid::TimeStepProposal fixed{4e-5, 0.5, 2e-5, "h/c"};
  EXPECT_EQ(fsi::solid::agree_time_step(fixed, TransportKind::mpi_port, true).dt, 2e-5);
}

}  // namespace
