// The time-step agreement between the two programs (coupler/time_step_agreement.hpp, used by
// fluid/ and solid/coupled_time_step.hpp): rank 0 plays the fluid, rank 1 the solid, as in an MPMD
// job where both share MPI_COMM_WORLD.
#include <gtest/gtest.h>
#include <mpi.h>

#include <limits>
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

/// Each rank proposes (stable, safety, fixed) of its program: rank 0 `fluid`, rank 1 `solid`;
/// the fluid also its smallest cell altitude, the solid its wave speed when it is coupled at
/// quadrature points (0: at its nodes).
Outcome agree(double fluid_stable, std::optional<double> fluid_fixed, double solid_stable,
              std::optional<double> solid_fixed, bool check = true,
              double fluid_cell = std::numeric_limits<double>::infinity(),
              double solid_wave_speed = 0.0) {
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  Outcome out;
  try {
    if (rank == 0) {
      fsi::fluid::TimeStepProposal p{fluid_stable, 0.8, fluid_fixed, "convective limit"};
      p.fluid_cell_size = fluid_cell;
      const auto r = fsi::fluid::agree_time_step(p, TransportKind::mpmd, check);
      out.dt = r.dt;
      out.fixed = r.fixed;
    } else {
      fsi::solid::TimeStepProposal p{solid_stable, 0.5, solid_fixed, "h/c"};
      p.cell_bound_wave_speed = solid_wave_speed;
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

TEST_F(TimeStepAgreement, FluidCellLimitBindsOnlyASolidCoupledAtQuadraturePoints) {
  const double inf = std::numeric_limits<double>::infinity();
  // Fluid cells of 2 mm, solid shear waves of 40 m/s: 0.65 * 2e-3 / 40 = 3.25e-5 s, times the
  // solid's safety 0.5, below the solid's own 0.5 * 4e-5.
  const double cell_stable = fsi::coupler::kFluidCellFraction * 2e-3 / 40.0;
  const Outcome quadrature = agree(1e-3, std::nullopt, 4e-5, std::nullopt, true, 2e-3, 40.0);
  EXPECT_EQ(quadrature.error, "");
  EXPECT_DOUBLE_EQ(quadrature.dt, 0.5 * cell_stable);
  // Coupled at its nodes (no wave speed sent), the fluid's cell size changes nothing.
  const Outcome nodes = agree(1e-3, std::nullopt, 4e-5, std::nullopt, true, 2e-3, 0.0);
  EXPECT_EQ(nodes.dt, 0.5 * 4e-5);
  // Without the fluid's half (no cell size), nothing either.
  const Outcome no_cells = agree(1e-3, std::nullopt, 4e-5, std::nullopt, true, inf, 40.0);
  EXPECT_EQ(no_cells.dt, 0.5 * 4e-5);
  // A fixed step between the two limits is refused, naming the fluid-cell limit on both ranks.
  const Outcome fixed = agree(1e-3, 3.5e-5, 4e-5, std::nullopt, true, 2e-3, 40.0);
  EXPECT_NE(fixed.error.find("fluid-cell limit of the quadrature-point coupling"),
            std::string::npos)
      << fixed.error;
  const Outcome fixed_below = agree(1e-3, 3e-5, 4e-5, std::nullopt, true, 2e-3, 40.0);
  EXPECT_EQ(fixed_below.error, "");
  EXPECT_EQ(fixed_below.dt, 3e-5);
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
