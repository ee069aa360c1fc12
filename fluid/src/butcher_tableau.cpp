// Built-in explicit Runge–Kutta tableaux, validation of user tableaux, and their stability regions.
#include "fsi/fluid/butcher_tableau.hpp"

#include <cmath>
#include <complex>

#include "fsi/common/error.hpp"

namespace fsi::fluid {
namespace {

// Exactness tolerance for user tableaux: entries are typed as decimals (1/3 as 0.3333333333333333),
// so the row sums can only be expected to hold to a few ulps of O(1) numbers.
constexpr double kTableauTolerance = 1e-12;

ButcherTableau built_in(std::string name, int order, std::vector<double> a, std::vector<double> b,
                        std::vector<double> c) {
  return make_tableau(std::move(name), order, std::move(a), std::move(b), std::move(c),
                      "built-in tableau");
}

}  // namespace

std::vector<std::string> tableau_names() {
  return {"forward_euler", "heun", "ssp_rk3", "kutta3", "rk4"};
}

ButcherTableau named_tableau(std::string_view name) {
  if (name == "forward_euler")
    return built_in("forward_euler", 1, {0.0}, {1.0}, {0.0});
  if (name == "heun")
    return built_in("heun", 2, {0, 0, 1, 0}, {0.5, 0.5}, {0, 1});
  if (name == "ssp_rk3") {
    // Shu–Osher's strong-stability-preserving RK3.
    return built_in("ssp_rk3", 3, {0, 0, 0, 1, 0, 0, 0.25, 0.25, 0}, {1.0 / 6, 1.0 / 6, 2.0 / 3},
                    {0, 1, 0.5});
  }
  if (name == "kutta3") {
    return built_in("kutta3", 3, {0, 0, 0, 0.5, 0, 0, -1, 2, 0}, {1.0 / 6, 2.0 / 3, 1.0 / 6},
                    {0, 0.5, 1});
  }
  if (name == "rk4") {
    return built_in("rk4", 4, {0, 0, 0, 0, 0.5, 0, 0, 0, 0, 0.5, 0, 0, 0, 0, 1, 0},
                    {1.0 / 6, 1.0 / 3, 1.0 / 3, 1.0 / 6}, {0, 0.5, 0.5, 1});
  }
  std::string known;
  for (const auto& n : tableau_names()) known += (known.empty() ? "" : ", ") + n;
  FSI_FAIL("unknown Runge-Kutta scheme '" << name << "' (expected one of: " << known << ")");
}

ButcherTableau make_tableau(std::string name, int order, std::vector<double> a,
                            std::vector<double> b, std::vector<double> c,
                            const std::string& where) {
  const int s = static_cast<int>(b.size());
  FSI_CHECK(s >= 1, where << ": a tableau needs at least one stage (b is empty)");
  FSI_CHECK(static_cast<int>(c.size()) == s,
            where << ": c has " << c.size() << " entries, expected " << s << " (the size of b)");
  FSI_CHECK(static_cast<int>(a.size()) == s * s, where << ": a has " << a.size()
                                                       << " entries, expected " << s * s << " ("
                                                       << s << " x " << s << ", row-major)");
  for (double v : a) FSI_CHECK(std::isfinite(v), where << ": a has a non-finite entry");
  for (double v : b) FSI_CHECK(std::isfinite(v), where << ": b has a non-finite entry");
  for (double v : c) FSI_CHECK(std::isfinite(v), where << ": c has a non-finite entry");
  double bsum = 0;
  for (int i = 0; i < s; ++i) {
    double row = 0;
    for (int j = 0; j < s; ++j) {
      const double v = a[static_cast<std::size_t>(i * s + j)];
      FSI_CHECK(j < i || v == 0.0, where << ": a(" << i + 1 << "," << j + 1 << ") = " << v
                                         << " but an explicit tableau is strictly lower "
                                            "triangular");
      row += v;
    }
    FSI_CHECK(std::abs(row - c[static_cast<std::size_t>(i)]) <= kTableauTolerance,
              where << ": c(" << i + 1 << ") = " << c[static_cast<std::size_t>(i)]
                    << " but the row sum of a is " << row
                    << " (Oks et al. 2022, eq. 18, require c_i = sum_j a_ij)");
    FSI_CHECK(
        i == 0 ? c[0] == 0.0 : c[static_cast<std::size_t>(i)] > 0.0,
        where << ": c(" << i + 1 << ") = " << c[static_cast<std::size_t>(i)]
              << (i == 0 ? " but the first stage of an explicit tableau has c = 0"
                         : " but the stage projection (eq. 19) divides by c_i: it must be > 0"));
    bsum += b[static_cast<std::size_t>(i)];
  }
  FSI_CHECK(std::abs(bsum - 1.0) <= kTableauTolerance,
            where << ": the weights b sum to " << bsum << ", expected 1 (consistency)");
  FSI_CHECK(order >= 1 && order <= 8, where << ": order " << order << " outside 1..8");
  ButcherTableau t;
  t.name = std::move(name);
  t.order = order;
  t.stages = s;
  t.a = std::move(a);
  t.b = std::move(b);
  t.c = std::move(c);
  return t;
}

double stability_modulus(const ButcherTableau& t, double re, double im) {
  // Stage values of y' = z y from y0 = 1: Y_i = 1 + z sum_j a_ij Y_j (explicit: j < i).
  const std::complex<double> z(re, im);
  std::vector<std::complex<double>> y(static_cast<std::size_t>(t.stages));
  std::complex<double> r = 1.0;
  for (int i = 0; i < t.stages; ++i) {
    std::complex<double> sum = 0.0;
    for (int j = 0; j < i; ++j) sum += t.a_ij(i, j) * y[static_cast<std::size_t>(j)];
    y[static_cast<std::size_t>(i)] = 1.0 + z * sum;
    r += z * t.b[static_cast<std::size_t>(i)] * y[static_cast<std::size_t>(i)];
  }
  return std::abs(r);
}

double stability_radius(const ButcherTableau& t, double theta) {
  const double dx = -std::cos(theta), dy = std::sin(theta);
  // |R| = 1 + O(r^{p+1}) near the origin on the imaginary axis; allow rounding of a few ulps.
  auto stable = [&](double r) { return stability_modulus(t, r * dx, r * dy) <= 1.0 + 1e-13; };
  // Geometric scan from tiny radii (the region may be a thin sliver near the imaginary axis for
  // forward Euler and Heun), then bisection on the first exit.
  double lo = 0.0, hi = -1.0;
  for (double r = 1e-8; r < 64.0; r *= 1.01) {
    if (!stable(r)) {
      hi = r;
      break;
    }
    lo = r;
  }
  if (hi < 0)
    return lo;
  for (int k = 0; k < 60; ++k) {
    const double mid = 0.5 * (lo + hi);
    (stable(mid) ? lo : hi) = mid;
  }
  return lo;
}

}  // namespace fsi::fluid
