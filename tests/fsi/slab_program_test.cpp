// The 3D chain of the immersed FSI, whole coupled runs through build/bin/fsirun: the scene
// configs/fsi-tiny-slab is configs/fsi-tiny extruded two fluid cells in z, slip walls on both z
// faces of the fluid and u_z = 0 on both z faces of the flag (plane strain). A flow independent of
// z is then a solution of the slab, and the slab must move the flag as the 2D scene does; its own
// rank count must not matter. Each TEST is registered as its own ctest test
// (tests/fsi/CMakeLists.txt).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "fsi/postprocess/qoi_table.hpp"
#include "program_run.hpp"

namespace {

namespace fs = std::filesystem;
using fsi::postprocess::QoiTable;
using fsi::postprocess::read_qoi_table;

using fsi::test::env_path;
using CoupledRun = fsi::test::ProgramRun;

/// fsirun on configs/<scene> with `fluid_ranks` fluid ranks, `steps` steps of dt = 2e-5 s (both
/// scenes at the same step: fixed, not the automatic one), into a fresh directory of the build
/// tree. points: the solid's coupling points (solid.coupling.points: nodes, the scenes' own, or
/// quadrature).
CoupledRun fsirun(const std::string& scene, int fluid_ranks, int steps,
                  const std::string& points = "nodes") {
  std::ostringstream end_time;
  end_time << "time.end_time=" << 2e-5 * steps;
  return fsi::test::fsirun("slab_" + scene + "_" + points + "_np" + std::to_string(fluid_ranks) +
                               "_" + std::to_string(steps),
                           {"--np-fluid", std::to_string(fluid_ranks), "--set", "time.dt=2e-5",
                            "--set", end_time.str(), "--set", "solid.coupling.points=" + points},
                           scene);
}

constexpr double kSlabThickness = 0.04;  // configs/fsi-tiny-slab/fluid.geo: t = 2 h

// --- The slab follows the 2D scene ------------------------------------------------------------
//
// Both runs: 300 steps of 2e-5 s (t = 6 ms, the inflow ramping up), the same cross-section mesh
// of the fluid (the slab's .geo extrudes the 2D surface mesh in two layers) and the same
// triangulation of the flag (extruded in two layers of tet10). A z-independent P1 (P2) field is
// exactly representable on the extruded tetrahedra, so the slab differs from the 2D run only in
// its discrete equations (tetrahedra in place of triangles), another discretisation of the same
// problem. Its bound comes from the 2D run's own sensitivity to its meshes, measured 2026-12-19
// (one fluid rank, largest over the rows, relative to |u(A)| and |(drag, lift)|):
//   solid mesh 10 mm -> 11 mm:  tip 1.5e-4, forces 1.6e-3;
//   fluid mesh 20 mm -> 21 mm:  tip 7.8e-3, forces 1.9e-2;
//   the slab against the 2D run: tip 2.2e-4 (|tip_z| 6e-5), forces 2.0e-3, on 1 and 2 ranks.
// The slab is about as close to the 2D run as a 10 % change of the 2D solid mesh. Tolerances: tip
// 1e-3, forces 5e-3 (a quarter to an eighth of the change a 5 % coarser 2D fluid mesh makes,
// and 2.5 to 4.5 times the slab's measured gap), so a slab that is further from the 2D problem than
// a 5 % change of the fluid mesh fails (every row but t = 0, where both are zero). Before the
// inlet's parabola left out the axis of the slip-bounded z faces (fluid/src/boundary_state.cpp),
// the slab's inflow vanished on both z faces and its tip and drag were half the 2D ones (measured).
constexpr double kTipTolerance = 1e-3;
constexpr double kForceTolerance = 5e-3;

void expect_slab_follows_2d(int fluid_ranks, const std::string& points = "nodes") {
  const CoupledRun flat = fsirun("fsi-tiny", fluid_ranks, 300, points);
  ASSERT_EQ(flat.status, 0) << flat.output;
  const CoupledRun slab = fsirun("fsi-tiny-slab", fluid_ranks, 300, points);
  ASSERT_EQ(slab.status, 0) << slab.output;

  const QoiTable a = read_qoi_table(flat.dir / "solid-qoi.csv");
  const QoiTable b = read_qoi_table(slab.dir / "solid-qoi.csv");
  ASSERT_EQ(a.rows(), b.rows());
  ASSERT_GT(a.rows(), 20u);
  double worst_tip = 0, worst_z = 0;
  for (std::size_t r = 0; r < a.rows(); ++r) {
    ASSERT_NEAR(a.column("time")[r], b.column("time")[r], 1e-12) << "row " << r;
    if (r == 0)
      continue;  // t = 0: at rest
    const double ax = a.column("tip_x")[r], ay = a.column("tip_y")[r];
    const double scale = std::hypot(ax, ay);
    ASSERT_GT(scale, 0.0) << "row " << r;
    const double gap = std::hypot(b.column("tip_x")[r] - ax, b.column("tip_y")[r] - ay) / scale;
    worst_tip = std::max(worst_tip, gap);
    worst_z = std::max(worst_z, std::abs(b.column("tip_z")[r]) / scale);
    EXPECT_LT(gap, kTipTolerance) << "row " << r << " (t = " << a.column("time")[r] << " s)";
  }
  // Plane strain: the mid-plane tip does not move in z, up to the asymmetry of the tetrahedra
  // cutting the extruded prisms (measured 6e-5 of |u(A)|).
  EXPECT_LT(worst_z, kTipTolerance);

  // The forces on the body (cylinder and flag): the slab's over its thickness, per unit depth.
  const QoiTable fa = read_qoi_table(flat.dir / "qoi.csv");
  const QoiTable fb = read_qoi_table(slab.dir / "qoi.csv");
  ASSERT_EQ(fa.rows(), fb.rows());
  double worst_force = 0;
  for (std::size_t r = 0; r < fa.rows(); ++r) {
    if (r == 0)
      continue;
    const double drag = fa.column("drag")[r], lift = fa.column("lift")[r];
    const double gap = std::hypot(fb.column("drag")[r] / kSlabThickness - drag,
                                  fb.column("lift")[r] / kSlabThickness - lift) /
                       std::hypot(drag, lift);
    worst_force = std::max(worst_force, gap);
    EXPECT_LT(gap, kForceTolerance) << "row " << r;
  }
  std::printf(
      "[ measured ] slab vs 2D on %d fluid rank(s), %s coupling: tip %.3e, tip_z %.3e of "
      "|u(A)|, forces per depth %.3e of |(drag, lift)|\n",
      fluid_ranks, points.c_str(), worst_tip, worst_z, worst_force);
}

TEST(FsiSlab, FollowsThe2DSceneOnOneFluidRank) {
  expect_slab_follows_2d(1);
}
TEST(FsiSlab, FollowsThe2DSceneOnTwoFluidRanks) {
  expect_slab_follows_2d(2);
}
// The same with the solid coupled at its quadrature points (14 per tet10, 6 per tri6; the degree-4
// rules of solid/coupling_points.hpp), same tolerances: measured 2026-12-19 the slab's tip within
// 4.0e-4 and its forces within 3.8e-3 of the 2D run's, whose own mesh changes give 1.3e-4 / 1.4e-3
// (solid 10 -> 11 mm) and 7.8e-3 / 1.9e-2 (fluid 20 -> 21 mm).
TEST(FsiSlab, QuadratureCouplingFollowsThe2DSceneOnOneFluidRank) {
  expect_slab_follows_2d(1, "quadrature");
}

// --- Rank independence of the 3D coupled run -------------------------------------------------
//
// The slab on 1 and 2 fluid ranks does the same arithmetic except for the order of the sums
// across the partition (halo sums, reductions, the spread forces of nodes on the cut), which
// changes last bits; after 100 steps they agree to 1.1e-14 (tip) and 8.9e-15 (forces) of each
// row's own size (measured 2026-12-19). 1e-10 leaves room for other compilers, while any
// partition-dependent term (a force counted on two ranks, a halo not updated) shows at the size
// of the term itself.
void expect_rank_independence(const std::string& points) {
  const CoupledRun one = fsirun("fsi-tiny-slab", 1, 100, points);
  ASSERT_EQ(one.status, 0) << one.output;
  const CoupledRun two = fsirun("fsi-tiny-slab", 2, 100, points);
  ASSERT_EQ(two.status, 0) << two.output;
  double worst_tip = 0, worst_force = 0;
  const QoiTable a = read_qoi_table(one.dir / "solid-qoi.csv");
  const QoiTable b = read_qoi_table(two.dir / "solid-qoi.csv");
  ASSERT_EQ(a.rows(), b.rows());
  ASSERT_EQ(a.column("time").back(), b.column("time").back());
  for (std::size_t r = 1; r < a.rows(); ++r) {
    double gap = 0, size = 0;
    for (const char* key : {"tip_x", "tip_y", "tip_z"}) {
      gap = std::hypot(gap, b.column(key)[r] - a.column(key)[r]);
      size = std::hypot(size, a.column(key)[r]);
    }
    ASSERT_GT(size, 0.0) << "row " << r;
    worst_tip = std::max(worst_tip, gap / size);
    EXPECT_LT(gap, 1e-10 * size) << "row " << r;
  }
  const QoiTable fa = read_qoi_table(one.dir / "qoi.csv");
  const QoiTable fb = read_qoi_table(two.dir / "qoi.csv");
  ASSERT_EQ(fa.rows(), fb.rows());
  for (std::size_t r = 1; r < fa.rows(); ++r) {
    double gap = 0, size = 0;
    for (const char* key : {"drag", "lift", "flag_drag", "flag_lift"}) {
      gap = std::hypot(gap, fb.column(key)[r] - fa.column(key)[r]);
      size = std::hypot(size, fa.column(key)[r]);
    }
    ASSERT_GT(size, 0.0) << "row " << r;
    worst_force = std::max(worst_force, gap / size);
    EXPECT_LT(gap, 1e-10 * size) << "row " << r;
  }
  std::printf(
      "[ measured ] slab on 1 vs 2 fluid ranks after 100 steps, %s coupling: tip %.3e, forces "
      "%.3e (relative)\n",
      points.c_str(), worst_tip, worst_force);
}

TEST(FsiSlab, OneAndTwoFluidRanksAgreeAfter100Steps) {
  expect_rank_independence("nodes");
}
// The quadrature-point coupling: the same reasoning and bound (measured 2.1e-14 tip, 2.3e-14
// forces, 2026-12-19).
TEST(FsiSlab, QuadratureCouplingOneAndTwoFluidRanksAgreeAfter100Steps) {
  expect_rank_independence("quadrature");
}

}  // namespace
