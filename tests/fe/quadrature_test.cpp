// Exactness of every tabulated simplex rule: all monomials up to the stated degree integrate to
// round-off, and at least one monomial of the next degree does not (so the degree is not
// understated).
#include "fsi/common/quadrature.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "fsi/common/error.hpp"

namespace {

using fsi::common::QuadratureRule;

double factorial(int n) {
  return n <= 1 ? 1.0 : n * factorial(n - 1);
}

// int over the reference simplex of prod_k xi_k^alpha_k = prod alpha_k! / (|alpha| + dim)!.
double exact_monomial_integral(const std::vector<int>& alpha) {
  double num = 1;
  int total = 0;
  for (int a : alpha) {
    num *= factorial(a);
    total += a;
  }
  return num / factorial(total + static_cast<int>(alpha.size()));
}

std::vector<std::vector<int>> monomials_of_degree(int dim, int degree) {
  std::vector<std::vector<int>> out;
  for (int a = 0; a <= degree; ++a) {
    if (dim == 2) {
      out.push_back({a, degree - a});
      continue;
    }
    for (int b = 0; a + b <= degree; ++b) out.push_back({a, b, degree - a - b});
  }
  return out;
}

struct Moment {
  double error;      // |quadrature - exact|
  double magnitude;  // sum_q |w_q f(xi_q)|: the scale of the round-off in the sum
};

Moment moment_error(const QuadratureRule& rule, const std::vector<int>& alpha) {
  double sum = 0, magnitude = 0;
  for (int q = 0; q < rule.num_points(); ++q) {
    double f = 1;
    for (int k = 0; k < rule.dim; ++k) f *= std::pow(rule.point(q)[k], alpha[k]);
    sum += rule.weights[q] * f;
    magnitude += std::abs(rule.weights[q] * f);
  }
  return {std::abs(sum - exact_monomial_integral(alpha)), magnitude};
}

constexpr double eps = std::numeric_limits<double>::epsilon();

class SimplexRules : public ::testing::TestWithParam<int> {};

TEST_P(SimplexRules, MonomialsUpToDegreeAreExact) {
  const int dim = GetParam();
  for (const QuadratureRule& rule : fsi::common::simplex_quadrature_rules(dim)) {
    for (int p = 0; p <= rule.degree; ++p) {
      for (const auto& alpha : monomials_of_degree(dim, p)) {
        const Moment m = moment_error(rule, alpha);
        // Summing n positive terms of size ~magnitude/n, plus 17-digit rounding of the tabulated
        // values: a few ulps of the magnitude.
        EXPECT_LE(m.error, 8 * eps * m.magnitude)
            << "dim " << dim << " rule of degree " << rule.degree << " monomial degree " << p;
      }
    }
  }
}

TEST_P(SimplexRules, NextDegreeIsNotExact) {
  const int dim = GetParam();
  for (const QuadratureRule& rule : fsi::common::simplex_quadrature_rules(dim)) {
    double worst = 0;
    for (const auto& alpha : monomials_of_degree(dim, rule.degree + 1)) {
      worst = std::max(worst, moment_error(rule, alpha).error);
    }
    // The smallest such error over all rules is ~1e-6 (12-point triangle rule): far above
    // round-off.
    EXPECT_GT(worst, 1e-8) << "dim " << dim << " rule of degree " << rule.degree
                           << " integrates degree " << rule.degree + 1 << " exactly";
  }
}

TEST_P(SimplexRules, PositiveWeightsInteriorPointsAndUnitSum) {
  const int dim = GetParam();
  for (const QuadratureRule& rule : fsi::common::simplex_quadrature_rules(dim)) {
    ASSERT_EQ(rule.dim, dim);
    ASSERT_EQ(rule.points.size(), rule.weights.size() * dim);
    double sum = 0;
    for (int q = 0; q < rule.num_points(); ++q) {
      EXPECT_GT(rule.weights[q], 0.0);
      double l0 = 1;
      for (int k = 0; k < dim; ++k) {
        EXPECT_GT(rule.point(q)[k], 0.0);
        l0 -= rule.point(q)[k];
      }
      EXPECT_GT(l0, 0.0);
      sum += rule.weights[q];
    }
    EXPECT_NEAR(sum, fsi::common::reference_simplex_volume(dim), 4 * eps);
  }
}

INSTANTIATE_TEST_SUITE_P(TriangleAndTetrahedron, SimplexRules, ::testing::Values(2, 3));

TEST(SimplexQuadrature, PicksCheapestRuleOfAtLeastTheDegree) {
  EXPECT_EQ(fsi::common::simplex_quadrature(2, 0).num_points(), 1);
  EXPECT_EQ(fsi::common::simplex_quadrature(2, 2).num_points(), 3);
  EXPECT_EQ(fsi::common::simplex_quadrature(2, 3).degree, 4);  // no positive 3rd-degree rule
  EXPECT_EQ(fsi::common::simplex_quadrature(2, 5).num_points(), 7);
  EXPECT_EQ(fsi::common::simplex_quadrature(3, 2).num_points(), 4);
  EXPECT_EQ(fsi::common::simplex_quadrature(3, 3).num_points(), 8);
  EXPECT_EQ(fsi::common::simplex_quadrature(3, 4).num_points(), 14);
  EXPECT_EQ(fsi::common::max_simplex_quadrature_degree(2), 6);
  EXPECT_EQ(fsi::common::max_simplex_quadrature_degree(3), 5);
  for (int dim : {2, 3}) {
    for (int p = 0; p <= fsi::common::max_simplex_quadrature_degree(dim); ++p) {
      const QuadratureRule& chosen = fsi::common::simplex_quadrature(dim, p);
      EXPECT_GE(chosen.degree, p);
      for (const QuadratureRule& other : fsi::common::simplex_quadrature_rules(dim)) {
        if (other.degree >= p) {
          EXPECT_LE(chosen.num_points(), other.num_points());
        }
      }
    }
  }
}

TEST(SimplexQuadrature, RefusesDegreeAboveTable) {
  try {
    fsi::common::simplex_quadrature(3, 9);
    FAIL() << "expected an error";
  } catch (const fsi::common::Error& e) {
    EXPECT_NE(std::string(e.what()).find("degree >= 9 on the tetrahedron (highest tabulated: 5)"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(fsi::common::simplex_quadrature(4, 1), fsi::common::Error);
  EXPECT_THROW(fsi::common::simplex_quadrature(2, -1), fsi::common::Error);
}

}  // namespace
