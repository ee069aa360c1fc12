// Butcher tableaux: order conditions, stability radii, and the checks on user tableaux.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "fsi/common/error.hpp"
#include "fsi/fluid/butcher_tableau.hpp"

namespace fsi::fluid {
namespace {

// The stability function of an explicit tableau is the polynomial sum_k z^k b^T A^{k-1} 1; a
// tableau of order p matches exp(z) in its first p + 1 coefficients, i.e. b^T A^{k-1} 1 = 1/k!.
double taylor_coefficient(const ButcherTableau& t, int k) {
  std::vector<double> v(static_cast<std::size_t>(t.stages), 1.0);  // A^{k-1} 1
  for (int m = 1; m < k; ++m) {
    std::vector<double> w(v.size(), 0.0);
    for (int i = 0; i < t.stages; ++i) {
      for (int j = 0; j < t.stages; ++j) w[i] += t.a_ij(i, j) * v[j];
    }
    v = w;
  }
  double s = 0;
  for (int i = 0; i < t.stages; ++i) s += t.b[i] * v[i];
  return s;
}

TEST(ButcherTableau, BuiltInTableauxMatchTheExponentialToTheirOrder) {
  for (const auto& name : tableau_names()) {
    const ButcherTableau t = named_tableau(name);
    double factorial = 1;
    for (int k = 1; k <= t.order; ++k) {
      factorial *= k;
      // Exact rationals stored as doubles: a few ulps.
      EXPECT_NEAR(taylor_coefficient(t, k), 1.0 / factorial, 1e-15) << name << " k = " << k;
    }
  }
}

TEST(ButcherTableau, SecondOrderConditionOfThirdOrderSchemes) {
  // Order 3 also needs b^T A c = 1/6 (the tree that the stability polynomial does not see).
  for (const char* name : {"ssp_rk3", "kutta3", "rk4"}) {
    const ButcherTableau t = named_tableau(name);
    double s = 0;
    for (int i = 0; i < t.stages; ++i) {
      for (int j = 0; j < t.stages; ++j) s += t.b[i] * t.a_ij(i, j) * t.c[j];
    }
    EXPECT_NEAR(s, 1.0 / 6.0, 1e-15) << name;
  }
}

TEST(ButcherTableau, StabilityRadiiOnTheAxes) {
  // Known limits: real axis 2 (Euler, Heun), 2.5127 (RK3), 2.7853 (RK4); imaginary axis 0 (Euler,
  // Heun), sqrt(3) (RK3), 2 sqrt(2) (RK4). Bisection resolves them to 1e-9.
  EXPECT_NEAR(stability_radius(named_tableau("forward_euler"), 0.0), 2.0, 1e-9);
  EXPECT_NEAR(stability_radius(named_tableau("heun"), 0.0), 2.0, 1e-9);
  EXPECT_NEAR(stability_radius(named_tableau("ssp_rk3"), 0.0), 2.5127453266, 1e-8);
  EXPECT_NEAR(stability_radius(named_tableau("rk4"), 0.0), 2.7852935634, 1e-8);
  const double half_pi = 0.5 * std::acos(-1.0);
  EXPECT_LT(stability_radius(named_tableau("forward_euler"), half_pi), 1e-6);
  EXPECT_LT(stability_radius(named_tableau("heun"), half_pi), 1e-2);
  EXPECT_NEAR(stability_radius(named_tableau("ssp_rk3"), half_pi), std::sqrt(3.0), 1e-6);
  EXPECT_NEAR(stability_radius(named_tableau("rk4"), half_pi), 2.0 * std::sqrt(2.0), 1e-6);
  // Forward Euler: the disc |1 + z| <= 1, radius 2 cos(theta) along the ray.
  EXPECT_NEAR(stability_radius(named_tableau("forward_euler"), 1.0), 2.0 * std::cos(1.0), 1e-8);
}

TEST(ButcherTableau, UnknownNameListsTheKnownOnes) {
  try {
    named_tableau("rk5");
    FAIL() << "no error";
  } catch (const common::Error& e) {
    EXPECT_NE(std::string(e.what()).find("ssp_rk3"), std::string::npos) << e.what();
  }
}

void expect_error(const std::vector<double>& a, const std::vector<double>& b,
                  const std::vector<double>& c, const std::string& fragment) {
  try {
    make_tableau("custom", 2, a, b, c, "fluid.yaml:3:5: time.tableau");
    FAIL() << "no error for " << fragment;
  } catch (const common::Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("fluid.yaml:3:5: time.tableau"), std::string::npos) << what;
    EXPECT_NE(what.find(fragment), std::string::npos) << what;
  }
}

TEST(ButcherTableau, UserTableauErrors) {
  expect_error({0, 0.5, 1, 0}, {0.5, 0.5}, {0, 1}, "strictly lower triangular");  // implicit
  expect_error({0, 0, 1, 0}, {0.5, 0.5}, {0, 0.5}, "row sum");                    // c != sum a
  expect_error({0, 0, 1, 0}, {0.5, 0.6}, {0, 1}, "sum to");                       // b
  expect_error({0, 0, 1}, {0.5, 0.5}, {0, 1}, "a has 3 entries");
  expect_error({0, 0, 0, 0}, {0.5, 0.5}, {0, 0}, "divides by c_i");
}

TEST(ButcherTableau, CustomHeunEqualsBuiltIn) {
  const ButcherTableau t = make_tableau("custom", 2, {0, 0, 1, 0}, {0.5, 0.5}, {0, 1}, "test");
  for (double theta : {0.0, 0.7, 1.5}) {
    EXPECT_EQ(stability_radius(t, theta), stability_radius(named_tableau("heun"), theta));
  }
}

}  // namespace
}  // namespace fsi::fluid
