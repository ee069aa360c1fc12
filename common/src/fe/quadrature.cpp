// Symmetric quadrature rules on the reference triangle and tetrahedron (see quadrature.hpp).
//
// Each rule is a list of symmetry orbits in barycentric coordinates with one weight per orbit. The
// digits below were refined to 40 digits from the published values by tests/fe/derive_quadrature.py
// (Gauss-Newton on the moment equations) and rounded to 17 significant digits; the tests check
// exactness to round-off and that the next degree is not exact.
#include "fsi/common/quadrature.hpp"

#include <algorithm>
#include <array>

#include "fsi/common/error.hpp"

namespace fsi::common {
namespace {

// Orbit kinds, named by the multiplicities of their distinct barycentric coordinates.
enum class Orbit {
  s3,    // triangle centroid (1/3,1/3,1/3)                        1 point
  s21,   // triangle (a,a,1-2a)                                     3 points
  s111,  // triangle (a,b,1-a-b)                                    6 points
  s4,    // tetrahedron centroid                                    1 point
  s31,   // tetrahedron (a,a,a,1-3a)                                4 points
  s22,   // tetrahedron (a,a,1/2-a,1/2-a)                           6 points
};

struct OrbitSpec {
  Orbit kind;
  double a = 0;
  double b = 0;
  double weight = 0;
};

// All distinct permutations of a barycentric tuple, appended as xi = (l1, .., l_dim).
template <std::size_t N>
void append_permutations(std::array<double, N> bary, double weight, QuadratureRule& rule) {
  std::sort(bary.begin(), bary.end());
  do {
    for (std::size_t k = 1; k < N; ++k) rule.points.push_back(bary[k]);
    rule.weights.push_back(weight);
  } while (std::next_permutation(bary.begin(), bary.end()));
}

void append_orbit(const OrbitSpec& o, QuadratureRule& rule) {
  switch (o.kind) {
    case Orbit::s3: append_permutations<3>({1.0 / 3, 1.0 / 3, 1.0 / 3}, o.weight, rule); break;
    case Orbit::s21: append_permutations<3>({o.a, o.a, 1 - 2 * o.a}, o.weight, rule); break;
    case Orbit::s111: append_permutations<3>({o.a, o.b, 1 - o.a - o.b}, o.weight, rule); break;
    case Orbit::s4: append_permutations<4>({0.25, 0.25, 0.25, 0.25}, o.weight, rule); break;
    case Orbit::s31: append_permutations<4>({o.a, o.a, o.a, 1 - 3 * o.a}, o.weight, rule); break;
    case Orbit::s22:
      append_permutations<4>({o.a, o.a, 0.5 - o.a, 0.5 - o.a}, o.weight, rule);
      break;
  }
}

QuadratureRule make_rule(int dim, int degree, const char* source,
                         std::initializer_list<OrbitSpec> orbits) {
  QuadratureRule rule;
  rule.dim = dim;
  rule.degree = degree;
  rule.source = source;
  for (const OrbitSpec& o : orbits) append_orbit(o, rule);
  return rule;
}

std::vector<QuadratureRule> triangle_rules() {
  std::vector<QuadratureRule> rules;
  rules.push_back(make_rule(2, 1, "centroid rule", {{Orbit::s3, 0, 0, 0.5}}));
  rules.push_back(make_rule(2, 2, "Strang & Fix 1973, 3-point interior rule",
                            {{Orbit::s21, 1.0 / 6, 0, 1.0 / 6}}));
  rules.push_back(make_rule(2, 4, "Dunavant 1985, degree 4, 6 points",
                            {{Orbit::s21, 0.44594849091596489, 0, 0.11169079483900573},
                             {Orbit::s21, 0.091576213509770743, 0, 0.054975871827660934}}));
  rules.push_back(make_rule(2, 5, "Radon 1948 / Dunavant 1985, degree 5, 7 points",
                            {{Orbit::s3, 0, 0, 0.1125},
                             {Orbit::s21, 0.10128650732345634, 0, 0.062969590272413576},
                             {Orbit::s21, 0.47014206410511509, 0, 0.06619707639425309}}));
  rules.push_back(
      make_rule(2, 6, "Dunavant 1985, degree 6, 12 points",
                {{Orbit::s21, 0.24928674517091042, 0, 0.058393137863189683},
                 {Orbit::s21, 0.063089014491502228, 0, 0.025422453185103408},
                 {Orbit::s111, 0.053145049844816947, 0.31035245103378441, 0.041425537809186788}}));
  return rules;
}

std::vector<QuadratureRule> tetrahedron_rules() {
  std::vector<QuadratureRule> rules;
  rules.push_back(make_rule(3, 1, "centroid rule", {{Orbit::s4, 0, 0, 1.0 / 6}}));
  rules.push_back(make_rule(3, 2, "Keast 1986, degree 2, 4 points (a = (5 - sqrt 5)/20)",
                            {{Orbit::s31, 0.13819660112501052, 0, 1.0 / 24}}));
  // Two S31 orbits give a one-parameter family of positive degree-3 rules (Keast's 5-point rule
  // has a negative centre weight); this member also integrates sum_i l_i^4 exactly. Derived here.
  rules.push_back(make_rule(3, 3, "two S31 orbits, derived in tests/fe/derive_quadrature.py",
                            {{Orbit::s31, 0.10695227393293068, 0, 0.018578672248022976},
                             {Orbit::s31, 0.32805469671142665, 0, 0.02308799441864369}}));
  rules.push_back(make_rule(3, 5, "Walkington 2000 / Keast 1986, degree 5, 14 points",
                            {{Orbit::s31, 0.092735250310891226, 0, 0.012248840519393658},
                             {Orbit::s31, 0.31088591926330061, 0, 0.018781320953002642},
                             {Orbit::s22, 0.045503704125649649, 0, 0.0070910034628469111}}));
  return rules;
}

}  // namespace

double reference_simplex_volume(int dim) {
  FSI_CHECK(dim == 2 || dim == 3, "reference simplex of dimension " << dim << " (expected 2 or 3)");
  return dim == 2 ? 0.5 : 1.0 / 6.0;
}

const std::vector<QuadratureRule>& simplex_quadrature_rules(int dim) {
  FSI_CHECK(dim == 2 || dim == 3,
            "quadrature on a simplex of dimension " << dim << " (expected 2 or 3)");
  // Built once, on first use; C++ guarantees thread-safe initialisation of local statics.
  static const std::vector<QuadratureRule> triangle = triangle_rules();
  static const std::vector<QuadratureRule> tetrahedron = tetrahedron_rules();
  return dim == 2 ? triangle : tetrahedron;
}

int max_simplex_quadrature_degree(int dim) {
  return simplex_quadrature_rules(dim).back().degree;
}

const QuadratureRule& simplex_quadrature(int dim, int min_degree) {
  const std::vector<QuadratureRule>& rules = simplex_quadrature_rules(dim);
  FSI_CHECK(min_degree >= 0, "quadrature degree " << min_degree << " (expected >= 0)");
  for (const QuadratureRule& rule : rules) {
    if (rule.degree >= min_degree)
      return rule;
  }
  FSI_FAIL("no quadrature rule of degree >= "
           << min_degree << " on the " << (dim == 2 ? "triangle" : "tetrahedron")
           << " (highest tabulated: " << rules.back().degree << ")");
}

}  // namespace fsi::common
