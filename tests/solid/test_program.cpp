// Regression runs of the `solid` program on shrunk copies of the Turek-Hron scenes (coarse mesh,
// short time), compared with tests/solid/data/regression.yaml; the same run on 2 ranks gives the
// same numbers (the solid is replicated); user errors and failed steps end the program with
// status 1, a message naming the problem, and (for a failed step) a summary saying so.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;

std::string env(const char* name) {
  const char* v = std::getenv(name);
  return v ? v : "";
}

struct Outcome {
  int status = -1;
  std::string log;
  fs::path dir;
};

/// Run `[mpiexec -n ranks] solid <scene>/solid.yaml args --output <dir> --force`.
Outcome run_solid(const std::string& scene, const std::string& args, const std::string& name,
                  int ranks = 1) {
  const fs::path bin = fs::path(env("FSI_BINARY_DIR")) / "bin" / "solid";
  const fs::path config = fs::path(env("FSI_SOURCE_DIR")) / "configs" / scene / "solid.yaml";
  Outcome out;
  out.dir = fs::path(env("FSI_BINARY_DIR")) / "tests" / "solid_program_runs" / name;
  fs::create_directories(out.dir.parent_path());
  const fs::path log = out.dir.string() + ".log";
  std::ostringstream cmd;
  if (ranks > 1) {
    cmd << env("MPIEXEC") << " -n " << ranks << " --oversubscribe ";
  }
  cmd << bin << " " << config << " " << args << " --output " << out.dir << " --force > " << log
      << " 2>&1";
  const int raw = std::system(cmd.str().c_str());
  out.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  out.log = text.str();
  return out;
}

YAML::Node regression(const std::string& key) {
  const fs::path file = fs::path(env("FSI_SOURCE_DIR")) / "tests/solid/data/regression.yaml";
  return YAML::LoadFile(file.string())[key];
}

/// Compare the summary's values with the stored ones: |a - b| <= abs + rel |b| (deal.II style).
void expect_matches(const YAML::Node& summary, const YAML::Node& expected) {
  const double rel = expected["relative_tolerance"].as<double>();
  const double abs = expected["absolute_tolerance"].as<double>();
  for (const auto& item : expected["values"]) {
    const std::string key = item.first.as<std::string>();
    ASSERT_TRUE(summary[key]) << "summary has no " << key;
    const double want = item.second.as<double>();
    const double got = summary[key].as<double>();
    EXPECT_LE(std::abs(got - want), abs + rel * std::abs(want)) << key << ": got " << got;
  }
}

TEST(SolidProgram, Csm1CoarseMatchesTheStoredRun) {
  const Outcome r = run_solid("turek-hron-csm1", "--set mesh.size=0.01", "csm1_coarse");
  ASSERT_EQ(r.status, 0) << r.log;
  const YAML::Node summary = YAML::LoadFile((r.dir / "summary.yaml").string());
  EXPECT_EQ(summary["status"].as<std::string>(), "completed");
  expect_matches(summary, regression("csm1_h0.01"));
  EXPECT_TRUE(fs::exists(r.dir / "solid.xdmf"));
  EXPECT_TRUE(fs::exists(r.dir / "qoi.csv"));
  EXPECT_TRUE(fs::exists(r.dir / "config.resolved.yaml"));
}

// CSM1 as a 3D slab (configs/turek-hron-csm1-slab: the flag extruded one thickness in z, u_z = 0
// on both z faces, tet10) against the 2D scene (tri6) at the same h: plane strain both ways, so
// the tips must agree up to the two meshes' discretisation errors. At h = 10 mm each run is within
// 0.71 % (2D) and 0.53 % (3D) of Turek & Hron's u(A), with the same sign (measured 2026-12-19),
// and their difference was 0.18 % (x) and 0.10 % (y); 0.5 % is the bound asked of the 3D solid,
// met with a margin of 2.7x. u_z is free inside the slab and held on its faces: it must vanish
// up to round-off of the solve (measured 7e-8 of u_y; bound 1e-6).
TEST(SolidProgram, Csm1SlabIn3DGivesThe2DTipDisplacement) {
  const Outcome flat = run_solid("turek-hron-csm1", "--set mesh.size=0.01", "csm1_2d_h0.01");
  const Outcome slab = run_solid("turek-hron-csm1-slab", "--set mesh.size=0.01", "csm1_slab_h0.01");
  ASSERT_EQ(flat.status, 0) << flat.log;
  ASSERT_EQ(slab.status, 0) << slab.log;
  const YAML::Node a = YAML::LoadFile((flat.dir / "summary.yaml").string());
  const YAML::Node b = YAML::LoadFile((slab.dir / "summary.yaml").string());
  for (const char* key : {"tip_displacement_x", "tip_displacement_y"}) {
    const double two_d = a[key].as<double>(), three_d = b[key].as<double>();
    EXPECT_LE(std::abs(three_d - two_d), 5e-3 * std::abs(two_d))
        << key << ": 3D slab " << three_d << ", 2D " << two_d;
  }
  EXPECT_LE(std::abs(b["tip_displacement_z"].as<double>()),
            1e-6 * std::abs(b["tip_displacement_y"].as<double>()));
}

TEST(SolidProgram, Csm3ShortMatchesTheStoredRunOnOneAndTwoRanks) {
  const std::string args = "--set mesh.size=0.01 --set time.dt=0.01 --set time.end_time=2.0";
  const Outcome one = run_solid("turek-hron-csm3", args, "csm3_short_np1");
  ASSERT_EQ(one.status, 0) << one.log;
  const YAML::Node s1 = YAML::LoadFile((one.dir / "summary.yaml").string());
  expect_matches(s1, regression("csm3_h0.01_dt0.01_t2"));
  const Outcome two = run_solid("turek-hron-csm3", args, "csm3_short_np2", 2);
  ASSERT_EQ(two.status, 0) << two.log;
  const YAML::Node s2 = YAML::LoadFile((two.dir / "summary.yaml").string());
  for (const char* key : {"tip_x_mean", "tip_x_amplitude", "tip_y_mean", "tip_y_amplitude",
                          "tip_y_frequency", "newton_iterations_total"}) {
    // Replicated ranks run the same code on the same data: identical to the last bit.
    EXPECT_EQ(s1[key].as<std::string>(), s2[key].as<std::string>()) << key;
  }
}

TEST(SolidProgram, UserErrorsExitWithStatusOneAndSayWhat) {
  const Outcome nu =
      run_solid("turek-hron-csm1", "--set mesh.size=0.02 --set material.lambda=-1e6", "bad_lambda");
  EXPECT_EQ(nu.status, 1);
  EXPECT_NE(nu.log.find("solid: error: "), std::string::npos) << nu.log;
  EXPECT_NE(nu.log.find("bulk modulus"), std::string::npos) << nu.log;
  const Outcome tag = run_solid(
      "turek-hron-csm1", "--set mesh.size=0.02 --set boundary_conditions.0.tag=nowhere", "bad_tag");
  EXPECT_EQ(tag.status, 1);
  EXPECT_NE(tag.log.find("tag 'nowhere' is not in the mesh"), std::string::npos) << tag.log;
  EXPECT_NE(tag.log.find("clamped"), std::string::npos) << tag.log;  // the tags it has
  EXPECT_FALSE(fs::exists(tag.dir / "summary.yaml"));  // refused before the first step
}

TEST(SolidProgram, AFailedStepKeepsTheOutputAndSaysWhy) {
  // A flag 10^4 times softer than CSM3's collapses under gravity: Newton cannot follow.
  const Outcome r = run_solid(
      "turek-hron-csm3",
      "--set mesh.size=0.02 --set material.mu=50 --set material.lambda=200 --set time.dt=0.05",
      "failed_step");
  EXPECT_EQ(r.status, 1) << r.log;
  EXPECT_NE(r.log.find("solid: error: Newmark step"), std::string::npos) << r.log;
  const YAML::Node summary = YAML::LoadFile((r.dir / "summary.yaml").string());
  EXPECT_EQ(summary["status"].as<std::string>(), "failed");
  EXPECT_NE(summary["failure"].as<std::string>().find("Newmark step"), std::string::npos);
  EXPECT_TRUE(fs::exists(r.dir / "solid.xdmf"));
  std::ifstream qoi(r.dir / "qoi.csv");
  int rows = 0;
  for (std::string line; std::getline(qoi, line);) ++rows;
  EXPECT_GE(rows, 2);  // header and at least the initial state
}

TEST(SolidProgram, HelpDescribesTheUsage) {
  const fs::path bin = fs::path(env("FSI_BINARY_DIR")) / "bin" / "solid";
  const std::string log = (fs::path(env("FSI_BINARY_DIR")) / "tests" / "solid_help.log").string();
  ASSERT_EQ(std::system((bin.string() + " --help > " + log + " 2>&1").c_str()), 0);
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_NE(text.str().find("solid CONFIG.yaml"), std::string::npos) << text.str();
}

}  // namespace
