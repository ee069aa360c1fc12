// Whole coupled runs: build/bin/fsirun launches the fluid and the solid programs as one MPMD job on
// the tiny scene configs/fsi-tiny (the FSI3 geometry on coarse meshes), and the tests read what
// the run wrote. Each TEST is registered as its own ctest test (tests/fsi/CMakeLists.txt).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "fsi/postprocess/qoi_table.hpp"
#include "fsi/postprocess/solid_series.hpp"
#include "program_run.hpp"

namespace {

namespace fs = std::filesystem;

using fsi::test::env_path;
using fsi::test::fsirun;
using fsi::test::ProgramRun;
using fsi::test::run_command;

/// The last row of the solid's series: the tip displacement at the end of the run.
std::array<double, 2> final_tip(const ProgramRun& run) {
  const auto table = fsi::postprocess::read_solid_series(run.dir / "solid-qoi.csv");
  return {table.column("tip_x").back(), table.column("tip_y").back()};
}

bool all_finite(const fsi::postprocess::QoiTable& table) {
  for (const auto& column : table.columns) {
    for (double v : column) {
      if (!std::isfinite(v))
        return false;
    }
  }
  return true;
}

// --- Regression: the tip after N steps, on 1 and 2 fluid ranks ----------------------------------
//
// Reference (tests/fsi/reference/fsi_tiny_tip.csv): the tip at steps 100, ..., 500, produced by
// this code with
//   fsirun configs/fsi-tiny --np-fluid 1 --set time.dt=2e-5 --set time.end_time=0.01
// (rows of solid-qoi.csv). Tolerance: 1e-9 of the displacement's magnitude at that step. The two
// rank counts do the same arithmetic except the order of the sums across the partition (halo
// sums, reductions), which changes last bits; measured, the 2-rank tip differs from the 1-rank one
// by 1e-15 relative after 500 steps. 1e-9 leaves room for other compilers and BLAS builds, while
// any change of the scheme (another force, time level or interpolation weight) moves the tip by far
// more (halving dt changes it by 3e-3 relative at step 500).
//
// The same with the solid coupled at its quadrature points (solid/coupling_points.hpp), against
// its own reference fsi_tiny_tip_quadrature.csv, produced the same way with
// --set solid.coupling.points=quadrature; the tolerance is the same for the same reasons.
void expect_reference_tip(int fluid_ranks, const std::string& points = "nodes") {
  std::vector<std::string> args{"--np-fluid", std::to_string(fluid_ranks), "--set", "time.dt=2e-5",
                                "--set",      "time.end_time=0.01"};
  std::string reference = "fsi_tiny_tip.csv";
  if (points != "nodes") {
    args.insert(args.end(), {"--set", "solid.coupling.points=" + points});
    reference = "fsi_tiny_tip_" + points + ".csv";
  }
  const ProgramRun run = fsirun("regression_" + points + "_np" + std::to_string(fluid_ranks), args);
  ASSERT_EQ(run.status, 0) << run.output;
  const auto ref = fsi::postprocess::read_qoi_table(env_path("FSI_SOURCE_DIR") / "tests" / "fsi" /
                                                    "reference" / reference);
  const auto got = fsi::postprocess::read_solid_series(run.dir / "solid-qoi.csv");
  const auto& t = got.column("time");
  for (std::size_t r = 0; r < ref.rows(); ++r) {
    const double step = ref.column("step")[r];
    std::size_t i = 0;
    while (i < t.size() && std::abs(t[i] / 2e-5 - step) > 1e-6) ++i;
    ASSERT_LT(i, t.size()) << "no row for step " << step << " in " << got.file;
    const double rx = ref.column("tip_x")[r], ry = ref.column("tip_y")[r];
    const double scale = std::hypot(rx, ry);
    ASSERT_GT(scale, 0.0);
    EXPECT_NEAR(got.column("tip_x")[i], rx, 1e-9 * scale) << "step " << step;
    EXPECT_NEAR(got.column("tip_y")[i], ry, 1e-9 * scale) << "step " << step;
  }
  // The volume record: the mean J (volume ratio) lies between the extremes of det F on every row,
  // and the summary carries the run's extremes (solid_j_min/solid_j_max).
  const auto& ratio = got.column("volume_ratio");
  const auto& j_min = got.column("j_min");
  const auto& j_max = got.column("j_max");
  for (std::size_t r = 0; r < ratio.size(); ++r) {
    EXPECT_GT(j_min[r], 0.0) << "row " << r;
    EXPECT_LE(j_min[r], ratio[r]) << "row " << r;
    EXPECT_GE(j_max[r], ratio[r]) << "row " << r;
  }
  std::ifstream summary(run.dir / "summary.yaml");
  const std::string text((std::istreambuf_iterator<char>(summary)), {});
  for (const char* key : {"solid_volume_ratio:", "solid_j_min:", "solid_j_max:"})
    EXPECT_NE(text.find(key), std::string::npos) << key << " missing in summary.yaml";
}

TEST(FsiRegression, TipAfter500StepsOnOneFluidRank) {
  expect_reference_tip(1);
}
TEST(FsiRegression, TipAfter500StepsOnTwoFluidRanks) {
  expect_reference_tip(2);
}
TEST(FsiRegression, QuadraturePointCouplingTipAfter500StepsOnOneFluidRank) {
  expect_reference_tip(1, "quadrature");
}
TEST(FsiRegression, QuadraturePointCouplingTipAfter500StepsOnTwoFluidRanks) {
  expect_reference_tip(2, "quadrature");
}

// --- Mirror symmetry: the mirrored meshes give the mirrored motion ---------------------------
//
// The scheme has no preferred side: reflected about the channel's mid-line y = H/2, every
// operator (EMAC convection, viscous term, projection, interpolation, spreading, the solid's
// stress) maps the solution to the reflected one. So fsi-tiny on its meshes reflected node by node
// (y -> H - y, each cell's node order reversed to keep it counter-clockwise) must move the tip as
// (x, -y) and turn the forces into (drag, -lift). This catches what a regression reference cannot:
// a bias with a fixed sign in y (a one-sided tie-break in the point search, an off-centre inflow
// profile, a sign slip in one component) that the reference would have recorded as correct. On
// FSI3 at 7.5 mm the mirrored meshes give the tip's mean y to 0.1 % of its negative at t = 5.5 s
// (docs/validation.md, "The mean of uy and the mesh"). The reflection: build/bin/mirror-msh
// (coupler/tools/mirror_msh.cpp).

/// A scene's config with its `mesh:` block's file replaced by `msh` (and the .geo's size dropped),
/// and the text `from` replaced by `to` (it must occur).
std::string with_mesh_file(const fs::path& yaml, const std::string& msh, const std::string& from,
                           const std::string& to) {
  std::ifstream in(yaml);
  std::ostringstream out;
  int replaced = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("  file: ", 0) == 0) {
      out << "  file: " << msh << "\n";
      continue;
    }
    if (line.rfind("  size: ", 0) == 0)
      continue;
    if (!from.empty()) {
      for (auto at = line.find(from); at != std::string::npos;
           at = line.find(from, at + to.size())) {
        line.replace(at, from.size(), to);
        ++replaced;
      }
    }
    out << line << "\n";
  }
  EXPECT_TRUE(from.empty() || replaced > 0) << "'" << from << "' is not in " << yaml;
  return out.str();
}

void expect_mirrored_motion(const std::string& points) {
  constexpr double H = 0.41;  // the channel's height (configs/turek-hron-fsi3/fluid.geo)
  const std::vector<std::string> args{"--set", "time.dt=2e-5",
                                      "--set", "time.end_time=0.01",
                                      "--set", "solid.coupling.points=" + points};
  const ProgramRun original = fsirun("mirror_" + points + "_original", args);
  ASSERT_EQ(original.status, 0) << original.output;

  // The mirrored scene: the original run's meshes reflected, the tip point A (0.6, 0.2) with them.
  const fs::path scene = original.dir.parent_path() / ("mirror_" + points + "_scene");
  fs::remove_all(scene);
  fs::create_directories(scene);
  const fs::path tiny = env_path("FSI_SOURCE_DIR") / "configs" / "fsi-tiny";
  for (const char* program : {"fluid", "solid"}) {
    const std::string msh = std::string(program) + ".msh";
    std::ostringstream mirror;  // build/bin/mirror-msh IN OUT H
    mirror << "'" << (env_path("FSI_BINARY_DIR") / "bin" / "mirror-msh").string() << "' '"
           << (original.dir / msh).string() << "' '" << (scene / msh).string() << "' " << H;
    const ProgramRun reflect = run_command(mirror.str());
    ASSERT_EQ(reflect.status, 0) << reflect.output;
    const bool solid = std::string(program) == "solid";
    std::ofstream(scene / (std::string(program) + ".yaml"))
        << with_mesh_file(tiny / (std::string(program) + ".yaml"), msh,
                          solid ? "x: [0.6, 0.2]" : "", solid ? "x: [0.6, 0.21]" : "");
  }
  const ProgramRun mirrored = fsirun("mirror_" + points + "_mirrored", args, scene.string());
  ASSERT_EQ(mirrored.status, 0) << mirrored.output;

  // Tolerance: the mirrored run does the same arithmetic but for the order of the sums over each
  // cell's nodes, which changes last bits: measured 2e-14 of the displacement's size (tip) and
  // 3e-14 (forces) after 500 steps, relative to each row's own size. 1e-9 (the regression's, above)
  // leaves room for other compilers, while tip_y itself is 7e-3 of the displacement at step 500, so
  // a one-sided bias of a millionth of it is caught.
  const auto a = fsi::postprocess::read_solid_series(original.dir / "solid-qoi.csv");
  const auto b = fsi::postprocess::read_solid_series(mirrored.dir / "solid-qoi.csv");
  ASSERT_EQ(a.rows(), b.rows());
  ASSERT_GT(a.rows(), 10u);
  double largest_y = 0, scale = 0;  // the run's largest displacement: early rows are ~0
  for (std::size_t r = 0; r < a.rows(); ++r)
    scale = std::max(scale, std::hypot(a.column("tip_x")[r], a.column("tip_y")[r]));
  for (std::size_t r = 0; r < a.rows(); ++r) {
    const double ax = a.column("tip_x")[r], ay = a.column("tip_y")[r];
    largest_y = std::max(largest_y, std::abs(ay));
    EXPECT_NEAR(b.column("tip_x")[r], ax, 1e-9 * scale) << "row " << r;
    EXPECT_NEAR(b.column("tip_y")[r], -ay, 1e-9 * scale) << "row " << r;
  }
  // The check has teeth only if the flag moves sideways at all in 500 steps.
  EXPECT_GT(largest_y, 1e-3 * std::abs(a.column("tip_x").back())) << "tip_y stays ~0";

  const auto fa = fsi::postprocess::read_qoi_table(original.dir / "qoi.csv");
  const auto fb = fsi::postprocess::read_qoi_table(mirrored.dir / "qoi.csv");
  ASSERT_EQ(fa.rows(), fb.rows());
  double force_scale = 0;
  for (std::size_t r = 0; r < fa.rows(); ++r)
    force_scale = std::max(force_scale, std::hypot(fa.column("drag")[r], fa.column("lift")[r]));
  for (std::size_t r = 0; r < fa.rows(); ++r) {
    const double drag = fa.column("drag")[r], lift = fa.column("lift")[r];
    EXPECT_NEAR(fb.column("drag")[r], drag, 1e-9 * force_scale) << "row " << r;
    EXPECT_NEAR(fb.column("lift")[r], -lift, 1e-9 * force_scale) << "row " << r;
  }
}

TEST(FsiSymmetry, MirroredMeshesGiveTheMirroredMotionWithNodalCoupling) {
  expect_mirrored_motion("nodes");
}
TEST(FsiSymmetry, MirroredMeshesGiveTheMirroredMotionWithQuadratureCoupling) {
  expect_mirrored_motion("quadrature");
}

// --- Stability at the extremes
// --------------------------------------------------------------------

TEST(FsiStability, StepAboveTheCriticalStepIsRefusedBeforeTheFirstStep) {
  const ProgramRun run = fsirun("dt_above_critical", {"--set", "time.dt=5e-4"});
  EXPECT_NE(run.status, 0) << run.output;
  EXPECT_NE(run.output.find("time.dt = 0.0005 s is above the stable step"), std::string::npos)
      << run.output;
}

TEST(FsiStability, UncheckedStepAboveTheCriticalStepStopsWithADiagnosisNotNaN) {
  // The start-up check switched off: the explicit coupling blows up, and the run must stop with a
  // diagnosis naming the step and the node, leaving only finite numbers in its outputs.
  const ProgramRun run = fsirun("dt_above_critical_unchecked", {"--set", "time.dt=5e-4", "--set",
                                                                "coupling.check_time_step=false"});
  EXPECT_NE(run.status, 0) << run.output;
  EXPECT_NE(run.output.find("unstable at dt = 0.0005 s"), std::string::npos) << run.output;
  EXPECT_TRUE(all_finite(fsi::postprocess::read_solid_series(run.dir / "solid-qoi.csv")));
  EXPECT_TRUE(all_finite(fsi::postprocess::read_qoi_table(run.dir / "fluid-qoi.csv")));
}

void expect_stable_run(const std::string& name, const std::vector<std::string>& sets) {
  std::vector<std::string> args;
  for (const auto& s : sets) {
    args.push_back("--set");
    args.push_back(s);
  }
  const ProgramRun run = fsirun(name, args);
  ASSERT_EQ(run.status, 0) << run.output;
  EXPECT_TRUE(all_finite(fsi::postprocess::read_solid_series(run.dir / "solid-qoi.csv")));
  EXPECT_TRUE(all_finite(fsi::postprocess::read_qoi_table(run.dir / "qoi.csv")));
  const auto tip = final_tip(run);
  // The flag is pushed downstream and stays within its own length of where it started.
  EXPECT_GT(std::hypot(tip[0], tip[1]), 0.0) << run.output;
  EXPECT_LT(std::hypot(tip[0], tip[1]), 0.35) << run.output;
}

TEST(FsiStability, TenTimesSofterFlagRunsWithTheAutomaticStep) {
  expect_stable_run("soft_flag", {"solid.material.mu=2.0e5", "solid.material.lambda=8.0e5"});
}

TEST(FsiStability, TenTimesStifferFlagRunsWithTheAutomaticStep) {
  expect_stable_run("stiff_flag", {"solid.material.mu=2.0e7", "solid.material.lambda=8.0e7"});
}

TEST(FsiStability, LighterFlagHalfTheFluidDensity) {
  expect_stable_run("density_ratio_0.5", {"solid.material.density=500"});
}

TEST(FsiStability, DenserFlagTwiceTheFluidDensity) {
  expect_stable_run("density_ratio_2", {"solid.material.density=2000"});
}

TEST(FsiStability, DenserFlagTenTimesTheFluidDensity) {
  expect_stable_run("density_ratio_10", {"solid.material.density=10000"});
}

// The same extremes with the solid coupled at its quadrature points (solid/coupling_points.hpp),
// as coarse as the fluid (20 mm): the step is then bound by the fluid's cells
// (coupler/time_step_agreement.hpp), 0.65 h_f / c = 1.56e-4 s on fsi-tiny. Measured on this mesh
// (2026-12-17, check off): stable to t = 0.05 s at 1.6e-4 and 2.0e-4 s, an element inverted at
// step 23 for 2.5e-4 s and at step 11 for 3.2e-4 s.
const std::vector<std::string> kQuadrature{"solid.coupling.points=quadrature",
                                           "solid.mesh.size=0.02"};

std::vector<std::string> with_sets(const std::vector<std::string>& sets) {
  std::vector<std::string> args;
  for (const auto& s : sets) {
    args.push_back("--set");
    args.push_back(s);
  }
  return args;
}

TEST(FsiStability, QuadratureCouplingStepAboveTheFluidCellLimitIsRefused) {
  // 1.6e-4 s lies between the fluid-cell limit (1.56e-4 s) and the solid's own stable step
  // (h_min / c = 7.5 mm / 44.7 m/s = 1.68e-4 s): only the fluid-cell limit refuses it.
  auto sets = kQuadrature;
  sets.push_back("time.dt=1.6e-4");
  const ProgramRun run = fsirun("quadrature_dt_above_limit", with_sets(sets));
  EXPECT_NE(run.status, 0) << run.output;
  EXPECT_NE(run.output.find("time.dt = 0.00016 s is above the stable step 0.000156218 s of the "
                            "fluid-cell limit of the quadrature-point coupling"),
            std::string::npos)
      << run.output;
}

TEST(FsiStability, QuadratureCouplingUncheckedStepAboveTheLimitStopsWithADiagnosisNotNaN) {
  auto sets = kQuadrature;
  sets.insert(sets.end(), {"time.dt=3.2e-4", "coupling.check_time_step=false"});
  const ProgramRun run = fsirun("quadrature_dt_above_limit_unchecked", with_sets(sets));
  EXPECT_EQ(run.status, 1) << "a clean stop, not a crash or a finished run:\n" << run.output;
  EXPECT_NE(run.output.find("the explicit coupling is unstable at dt = 0.00032 s"),
            std::string::npos)
      << run.output;
  EXPECT_TRUE(all_finite(fsi::postprocess::read_solid_series(run.dir / "solid-qoi.csv")));
  EXPECT_TRUE(all_finite(fsi::postprocess::read_qoi_table(run.dir / "fluid-qoi.csv")));
}

TEST(FsiStability, QuadratureCouplingStiffAndDenseFlagsRunWithTheAutomaticStep) {
  auto stiff = kQuadrature;
  stiff.insert(stiff.end(), {"solid.material.mu=2.0e7", "solid.material.lambda=8.0e7"});
  expect_stable_run("quadrature_stiff_flag", stiff);
  auto soft = kQuadrature;
  soft.insert(soft.end(), {"solid.material.mu=2.0e5", "solid.material.lambda=8.0e5"});
  expect_stable_run("quadrature_soft_flag", soft);
  auto dense = kQuadrature;
  dense.push_back("solid.material.density=10000");
  expect_stable_run("quadrature_density_ratio_10", dense);
}

TEST(FsiStability, StronglyDeformingFlagKeepsPositiveJacobianOrStopsNamingTheCell) {
  // A flag 1000x softer than FSI3's in the same flow, for 1 s: it folds over (measured
  // 2026-12-17: the tip moved 0.31 m, 90 % of the flag's length, by t = 0.19 s, and at t = 0.2 s a
  // cell inverted). Every completed step has passed FsiSolid's det F > 0 check at every quadrature
  // point; a step that would invert a cell stops the run naming the cell, and the last good state
  // is kept in solid.xdmf. The deformation is asserted too, so that a flag that hardly moves
  // cannot pass.
  const ProgramRun run =
      fsirun("strong_deformation", {"--set", "solid.material.mu=2.0e3", "--set",
                                    "solid.material.lambda=8.0e3", "--set", "time.end_time=1.0"});
  const auto table = fsi::postprocess::read_solid_series(run.dir / "solid-qoi.csv");
  double largest = 0.0;
  for (std::size_t i = 0; i < table.rows(); ++i) {
    largest = std::max(largest, std::hypot(table.column("tip_x")[i], table.column("tip_y")[i]));
  }
  EXPECT_GT(largest, 0.1) << "the tip moved at most " << largest << " m: no strong deformation";
  EXPECT_TRUE(all_finite(fsi::postprocess::read_solid_series(run.dir / "solid-qoi.csv")));
  // This flag folds until a cell would invert (measured at t = 0.2 s): the run must stop there,
  // cleanly. A run that ends normally would mean the check no longer sees the inversion, or the
  // flag no longer folds this far; either needs a look, not a pass.
  ASSERT_EQ(run.status, 1) << "a clean stop (user-level error), not a crash or a finished run:\n"
                           << run.output;
  EXPECT_NE(run.output.find("solid: error: step "), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("(tri6) is inverted"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("the last good state (step "), std::string::npos) << run.output;
  // solid.xdmf holds a state after t = 0 (output.every is 0 in fsi-tiny: only the initial
  // state would be there otherwise).
  std::ifstream xdmf(run.dir / "solid.xdmf");
  const std::string text((std::istreambuf_iterator<char>(xdmf)), {});
  EXPECT_NE(text.find("Time Value=\"0\""), text.rfind("Time Value=")) << text;
}

// --- The launcher
// -----------------------------------------------------------------------------------

TEST(Fsirun, ComposesTheMpmdCommandOfACoupledScene) {
  const ProgramRun run =
      fsirun("dry_run", {"--np-fluid", "2", "--set", "fluid.mesh.size=0.03", "--set",
                         "solid.mesh.size=0.015", "--set", "time.end_time=1", "--dry-run"});
  ASSERT_EQ(run.status, 0) << run.output;
  // fluid on 2 ranks with its own and the shared override, then the solid with its own.
  EXPECT_NE(run.output.find("-np 2 "), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("fluid.yaml --output"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("--set mesh.size=0.03 --set time.end_time=1 : -np 1 "),
            std::string::npos)
      << run.output;
  EXPECT_NE(run.output.find("solid.yaml --output"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("--set mesh.size=0.015 --set time.end_time=1"), std::string::npos)
      << run.output;
}

TEST(Fsirun, RunsAOneProgramSceneAlone) {
  const ProgramRun run = fsirun("alone_dry_run", {"--dry-run"}, "turek-hron-csm1");
  ASSERT_EQ(run.status, 0) << run.output;
  EXPECT_NE(run.output.find("solid alone"), std::string::npos) << run.output;
  EXPECT_EQ(run.output.find(" : "), std::string::npos) << run.output;
}

TEST(Fsirun, RefusesAnUnknownSceneListingTheKnownOnes) {
  const ProgramRun run = fsirun("unknown", {"--dry-run"}, "no-such-scene");
  EXPECT_EQ(run.status, 2) << run.output;
  EXPECT_NE(run.output.find("no scene"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("turek-hron-fsi3"), std::string::npos) << run.output;
}

// --- fsi-statistics: re-analysing a finished run
// -----------------------------------------------------------------------------

/// A run directory as a coupled run leaves it, as far as fsi-statistics reads it: the resolved
/// fluid config (its coupling block) and qoi.csv. The tip: 34.38 mm at 5.3 Hz (FSI3's uy); the
/// lift: 2.22 + 149.78 sin at the tip's frequency plus a 45 N tone at 110.7 Hz, the kind of
/// content the immersed coupling adds to forces (postprocess/periodic_statistics.hpp).
fs::path synthetic_run_directory(const std::string& name, bool ended = true, int first_row = 0,
                                 int last_row = 6000) {
  const fs::path dir = env_path("FSI_BINARY_DIR") / "tests" / "fsi_runs" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "fluid.config.resolved.yaml")
      << "coupling:\n  reference: {lift_amplitude: 149.78, tip_y_amplitude: 34.38e-3}\n";
  // An ended run has qoi.csv; one still going or stopped has only the two programs' series,
  // which carry the body's force in two parts: here the cylinder 30 %, the flag 70 %.
  std::ofstream joined, fluid, solid;
  if (ended) {
    joined.open(dir / "qoi.csv");
    joined << "time,tip_x,tip_y,drag,lift\n";
  } else {
    fluid.open(dir / "fluid-qoi.csv");
    fluid << "time,body_drag,body_lift\n";
    solid.open(dir / "solid-qoi.csv");
    solid << "time,tip_x,tip_y,flag_drag,flag_lift\n";
  }
  for (auto* out : {&joined, &fluid, &solid}) out->precision(17);  // the parts add up exactly
  const double pi = 3.14159265358979323846, f = 5.3;
  for (int i = first_row; i <= last_row; ++i) {
    const double t = 3e-4 * i;
    const double tip_x = -2.69e-3 + 2.53e-3 * std::cos(4 * pi * f * t);
    const double tip_y = 34.38e-3 * std::sin(2 * pi * f * t);
    const double drag = 457.3 + 22.66 * std::sin(4 * pi * f * t);
    const double lift =
        2.22 + 149.78 * std::sin(2 * pi * f * t + 0.7) + 45 * std::sin(2 * pi * 110.7 * t);
    if (ended) {
      joined << t << "," << tip_x << "," << tip_y << "," << drag << "," << lift << "\n";
    } else {
      fluid << t << "," << 0.3 * drag << "," << 0.3 * lift << "\n";
      solid << t << "," << tip_x << "," << tip_y << "," << 0.7 * drag << "," << 0.7 * lift << "\n";
    }
  }
  return dir;
}

ProgramRun fsi_statistics(const fs::path& dir, const std::string& args = "") {
  std::ostringstream cmd;  // a stream, not operator+ chains (GCC 12's false -Wrestrict on those)
  cmd << "'" << (env_path("FSI_BINARY_DIR") / "bin" / "fsi-statistics").string() << "' '"
      << dir.string() << "' " << args;
  return run_command(cmd.str());
}

double summary_value(const fs::path& file, const std::string& key) {
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind(key + ": ", 0) == 0)
      return std::stod(line.substr(key.size() + 2));
  }
  ADD_FAILURE() << key << " not in " << file;
  return std::nan("");
}

TEST(FsiStatistics, ReanalysesARunDirectoryWithOtherSettings) {
  const fs::path dir = synthetic_run_directory("statistics_ended");
  const ProgramRun filtered = fsi_statistics(dir);
  ASSERT_EQ(filtered.status, 0) << filtered.output;
  EXPECT_NE(filtered.output.find("lift_amplitude"), std::string::npos) << filtered.output;
  // The tone leaks into the kept harmonics: statistics_test.cpp measures at most 2.8 N for two
  // tones of 45 and 40 N; this one tone leaks less, 3 N is a bound.
  EXPECT_NEAR(summary_value(dir / "statistics.yaml", "lift_amplitude"), 149.78, 3.0);
  EXPECT_NEAR(summary_value(dir / "statistics.yaml", "lift_frequency"), 5.3, 0.01);
  EXPECT_NEAR(summary_value(dir / "statistics.yaml", "drag_frequency"), 10.6, 0.02);
  EXPECT_NEAR(summary_value(dir / "statistics.yaml", "tip_y_amplitude_error"), 0.0, 1e-3);
  // The raw samples' max and min over the same window carry the tone (~45 N wider).
  EXPECT_GT(summary_value(dir / "statistics.yaml", "lift_raw_amplitude"), 149.78 + 30.0);
  // force_harmonics 0, the raw rules on the force itself: the tone's midline crossings split
  // the periods, and the amplitude is off by tens of N (117.5 N here).
  const ProgramRun raw = fsi_statistics(dir, "--set coupling.force_harmonics=0");
  ASSERT_EQ(raw.status, 0) << raw.output;
  EXPECT_GT(std::abs(summary_value(dir / "statistics.yaml", "lift_amplitude") - 149.78), 10.0);
}

TEST(FsiStatistics, AnalysesARunStillGoingFromItsTwoSeries) {
  const fs::path dir = synthetic_run_directory("statistics_running", false);
  const ProgramRun run = fsi_statistics(dir);
  ASSERT_EQ(run.status, 0) << run.output;
  // The cylinder's and the flag's parts add up to the body's force, as at the end of a run: the
  // same figures as the ended run's to rounding.
  const fs::path ended = synthetic_run_directory("statistics_running_ended");
  ASSERT_EQ(fsi_statistics(ended).status, 0);
  for (const char* key : {"lift_amplitude", "drag_mean", "tip_y_amplitude"}) {
    const double reference = summary_value(ended / "statistics.yaml", key);
    EXPECT_NEAR(summary_value(dir / "statistics.yaml", key), reference, 1e-9 * std::abs(reference))
        << key;
  }
  EXPECT_NEAR(summary_value(dir / "statistics.yaml", "tip_y_amplitude_error"), 0.0, 1e-3);
}

TEST(FsiStatistics, JoinsThePartsOfAResumedRun) {
  // A run stopped at row 4000 after a checkpoint at row 3400, resumed from it: the first part
  // holds rows 0-4000, the second 3401-6000 (the rows after its restart step, docs/operations.md).
  const fs::path first = synthetic_run_directory("statistics_part1", false, 0, 4000);
  const fs::path second = synthetic_run_directory("statistics_part2", false, 3401, 6000);
  const fs::path whole = synthetic_run_directory("statistics_whole", false);
  ASSERT_EQ(fsi_statistics(whole).status, 0);
  std::string second_argument = "'";  // appended, not operator+ (GCC 12's false -Wrestrict)
  second_argument += second.string();
  second_argument += "'";
  const ProgramRun parts = fsi_statistics(first, second_argument);
  ASSERT_EQ(parts.status, 0) << parts.output;
  EXPECT_EQ(summary_value(second / "statistics.yaml", "parts"), 2.0);
  for (const char* key : {"tip_y_window_start", "tip_y_mean", "lift_amplitude", "drag_mean"}) {
    EXPECT_DOUBLE_EQ(summary_value(second / "statistics.yaml", key),
                     summary_value(whole / "statistics.yaml", key))
        << key;
  }
  // The second part alone starts at t = 1.02 s: fewer periods, a later first window.
  ASSERT_EQ(fsi_statistics(second).status, 0);
  EXPECT_EQ(summary_value(second / "statistics.yaml", "parts"), 1.0);
}

TEST(FsiStatistics, RefusesWhatIsNotACoupledRunDirectory) {
  const fs::path empty = env_path("FSI_BINARY_DIR") / "tests" / "fsi_runs" / "statistics_empty";
  fs::remove_all(empty);
  fs::create_directories(empty);
  const ProgramRun missing = fsi_statistics(empty);
  EXPECT_EQ(missing.status, 1) << missing.output;
  EXPECT_NE(missing.output.find("fluid.config.resolved.yaml not found"), std::string::npos)
      << missing.output;
  const fs::path dir = synthetic_run_directory("statistics_bad_set");
  const ProgramRun bad = fsi_statistics(dir, "--set coupling.force_harmonics=-1");
  EXPECT_EQ(bad.status, 1) << bad.output;
  EXPECT_NE(bad.output.find("force_harmonics"), std::string::npos) << bad.output;
  const ProgramRun typo = fsi_statistics(dir, "--set coupling.force_harmonic=3");
  EXPECT_EQ(typo.status, 1) << typo.output;
  EXPECT_NE(typo.output.find("did you mean 'force_harmonics'"), std::string::npos) << typo.output;
  const ProgramRun other = fsi_statistics(dir, "--set time.end_time=3");
  EXPECT_EQ(other.status, 1) << other.output;
  EXPECT_NE(other.output.find("only coupling.* keys"), std::string::npos) << other.output;
}

}  // namespace
