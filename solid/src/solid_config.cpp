// The solid.yaml reader: each key is documented here, where it is read.
#include "fsi/solid/solid_config.hpp"

#include <algorithm>
#include <cmath>

#include "fsi/common/error.hpp"

namespace fsi::solid {
namespace {

using fsi::common::config::Block;

std::string where_of(const Block& b) {
  return b.location() + ": " + (b.path().empty() ? std::string("solid") : b.path());
}

std::array<double, 3> read_vector(Block& b, const std::string& key, const std::string& doc,
                                  const std::string& unit) {
  const std::vector<double> v =
      b.get<std::vector<double>>(key).doc(doc).unit(unit).non_empty().required();
  b.check(v.size() >= 2 && v.size() <= 3, key, "must have 2 (2D) or 3 (3D) components");
  std::array<double, 3> out{0.0, 0.0, 0.0};
  for (std::size_t k = 0; k < v.size() && k < 3; ++k) {
    out[k] = v[k];
  }
  return out;
}

SolidMeshSettings read_mesh(Block b, const std::filesystem::path& config_file) {
  SolidMeshSettings m;
  const std::string file =
      b.get<std::string>("file")
          .doc(
              "the solid mesh: a .geo meshed at run time with quadratic cells (tri6/tet10), or a "
              ".msh (must be quadratic); relative to the config file's folder")
          .non_empty()
          .required();
  m.file = config_file.parent_path() / file;
  m.size = b.get<double>("size")
               .unit("m")
               .doc(".geo only: the mesh size, the .geo's parameter h (the scene's resolution)")
               .positive()
               .optional();
  b.check(!m.size || m.file.extension() == ".geo", "size",
          "is only meaningful for a .geo geometry (the mesh " + file + " is read as it is)");
  m.parameters = common::read_geo_parameters(b, m.file.extension() == ".geo");
  return m;
}

void read_material(Block b, SolidConfig& c) {
  const std::string law = b.get<std::string>("law")
                              .doc(
                                  "st_venant_kirchhoff (the Turek-Hron solid) or neo_hookean "
                                  "(Oks et al. 2022, eq. 34)")
                              .one_of({"st_venant_kirchhoff", "neo_hookean"})
                              .required();
  c.law = law == "neo_hookean" ? MaterialLaw::neo_hookean : MaterialLaw::st_venant_kirchhoff;
  c.density =
      b.get<double>("density").unit("kg/m^3").doc("reference density rho_0").positive().required();
  const auto young = b.get<double>("young")
                         .unit("Pa")
                         .doc("Young's modulus E (with poisson)")
                         .positive()
                         .optional();
  const auto poisson = b.get<double>("poisson")
                           .doc(
                               "Poisson's ratio nu (with young); nu -> 0.5 locks, see "
                               "docs/solid.md")
                           .greater_than(-1.0)
                           .less_than(0.5)
                           .optional();
  const auto mu =
      b.get<double>("mu").unit("Pa").doc("Lame shear modulus (with lambda)").positive().optional();
  const auto lambda =
      b.get<double>("lambda").unit("Pa").doc("Lame's first parameter (with mu)").optional();
  const auto shear = b.get<double>("shear_modulus")
                         .unit("Pa")
                         .doc("shear modulus G (with bulk_modulus)")
                         .positive()
                         .optional();
  const auto bulk = b.get<double>("bulk_modulus")
                        .unit("Pa")
                        .doc("bulk modulus K (with shear_modulus)")
                        .positive()
                        .optional();
  if (b.documenting()) {
    c.lame = LameParameters::from_young_poisson(1.0, 0.3, "reference");
    return;
  }
  b.finish();  // a misspelt constant ("poison") is reported as such, before the pair rules
  const int pairs = (young || poisson ? 1 : 0) + (mu || lambda ? 1 : 0) + (shear || bulk ? 1 : 0);
  b.check(pairs == 1, "law",
          "needs exactly one pair of elastic constants: young + poisson, mu + lambda, or "
          "shear_modulus + bulk_modulus");
  const std::string where = where_of(b);
  if (young || poisson) {
    b.check(young.has_value(), "young", "is required with poisson");
    b.check(poisson.has_value(), "poisson", "is required with young");
    c.lame = LameParameters::from_young_poisson(*young, *poisson, where);
  } else if (mu || lambda) {
    b.check(mu.has_value(), "mu", "is required with lambda");
    b.check(lambda.has_value(), "lambda", "is required with mu");
    c.lame = LameParameters::from_lame(*mu, *lambda, where);
  } else {
    b.check(shear.has_value(), "shear_modulus", "is required with bulk_modulus");
    b.check(bulk.has_value(), "bulk_modulus", "is required with shear_modulus");
    c.lame = LameParameters::from_shear_bulk(*shear, *bulk, where);
  }
}

std::array<bool, 3> read_components(Block& b) {
  const std::vector<std::string> names =
      b.get<std::vector<std::string>>("components")
          .doc("which displacement components are prescribed (default: all)")
          .one_of({"x", "y", "z"})
          .non_empty()
          .or_default({"x", "y", "z"});
  std::array<bool, 3> on{false, false, false};
  for (const std::string& n : names) {
    on[n[0] - 'x'] = true;
  }
  return on;
}

void read_boundary_conditions(Block root, BoundaryConditions& bc) {
  for (Block& item : root.list("boundary_conditions")
                         .doc("conditions on named mesh tags (boundary physical groups, or named "
                              "points for fixed/displacement)")
                         .non_empty()
                         .required()) {
    const std::string tag = item.get<std::string>("tag")
                                .doc("mesh tag (Gmsh physical group name)")
                                .non_empty()
                                .required();
    const std::string where = where_of(item);
    item.variant("type")
        .doc("kind of condition")
        .branch("fixed", "zero displacement (Oks et al. 2022, eq. 28 with d_D = 0)",
                [&](Block& v) {
                  bc.dirichlet.push_back({tag, read_components(v), {0.0, 0.0, 0.0}, where});
                })
        .branch("displacement", "prescribed displacement (ramped with the load in statics)",
                [&](Block& v) {
                  DirichletCondition d{tag, read_components(v), {}, where};
                  d.value = read_vector(v, "value", "prescribed displacement", "m");
                  bc.dirichlet.push_back(d);
                })
        .branch(
            "traction", "dead traction per unit reference area (Oks et al. 2022, eq. 29)",
            [&](Block& v) {
              bc.tractions.push_back({tag, read_vector(v, "value", "traction t_0", "Pa"), where});
            })
        .branch("pressure", "follower pressure on the current surface, positive into the solid",
                [&](Block& v) {
                  bc.pressures.push_back(
                      {tag, v.get<double>("value").unit("Pa").doc("pressure p").required(), where});
                })
        .required();
  }
}

NewtonSettings read_newton(Block b) {
  NewtonSettings n;
  n.max_iterations = b.get<int>("max_iterations")
                         .doc("Newton iterations per step before the step counts as failed")
                         .min(1)
                         .or_default(n.max_iterations);
  n.residual_tolerance = b.get<double>("residual_tolerance")
                             .doc("converged when |r| <= this * |r_0| (and the increment test)")
                             .positive()
                             .less_than(1.0)
                             .or_default(n.residual_tolerance);
  n.absolute_residual_tolerance =
      b.get<double>("absolute_residual_tolerance")
          .doc("or when |r| <= this * mu * L^(dim-1) (a residual at round-off level)")
          .positive()
          .or_default(n.absolute_residual_tolerance);
  n.increment_tolerance = b.get<double>("increment_tolerance")
                              .doc("and |du|_inf <= this * L, L the body's bounding-box diagonal")
                              .positive()
                              .or_default(n.increment_tolerance);
  n.divergence_factor = b.get<double>("divergence_factor")
                            .doc("|r| / |r_0| above this counts as divergence")
                            .greater_than(1.0)
                            .or_default(n.divergence_factor);
  n.verbose = b.get<bool>("verbose")
                  .doc("log every Newton iteration (|r|, |du|, observed order) at info level")
                  .or_default(false);
  return n;
}

std::vector<PointSettings> read_points(Block root) {
  std::vector<PointSettings> points;
  for (Block& item : root.list("points")
                         .doc("material points whose displacement is recorded: qoi.csv "
                              "<name>_x, <name>_y; summary <name>_displacement_x (static) or "
                              "<name>_x_mean, _amplitude, _frequency (dynamic)")
                         .or_empty()) {
    PointSettings p;
    p.name = item.get<std::string>("name").doc("column prefix").non_empty().required();
    p.x = item.get<std::vector<double>>("x").unit("m").doc("reference position").required();
    item.check(p.x.size() == 2 || p.x.size() == 3, "x", "must have 2 or 3 coordinates");
    p.where = where_of(item);
    points.push_back(std::move(p));
  }
  return points;
}

void read_static(Block& root, SolidConfig& c) {
  c.analysis = AnalysisKind::static_equilibrium;
  Block b = root.block("load_stepping").doc("static analysis: load increments").or_empty();
  c.load_stepping.steps = b.get<int>("steps")
                              .doc("equal load increments from 0 to the full load")
                              .min(1)
                              .or_default(c.load_stepping.steps);
  c.load_stepping.max_cuts = b.get<int>("max_cuts")
                                 .doc("halvings of a failing increment before the run stops")
                                 .min(0)
                                 .max(30)
                                 .or_default(c.load_stepping.max_cuts);
}

void read_dynamic(Block& root, SolidConfig& c) {
  c.analysis = AnalysisKind::dynamic;
  const bool coupled = root.contains("coupling");
  Block t = root.block("time").doc("dynamic analysis: time stepping").required();
  c.time.dt = t.get<double>("dt")
                  .unit("s")
                  .doc("time step (required unless coupled)")
                  .positive()
                  .optional();
  t.check(coupled || c.time.dt.has_value() || t.documenting(), "dt",
          "is required for a dynamic run");
  c.time.end_time =
      t.get<double>("end_time").unit("s").doc("simulated end time").positive().required();
  c.time.max_steps =
      t.get<int>("max_steps").doc("stop after this many steps (0: no limit)").min(0).or_default(0);
  Block n =
      root.block("newmark").doc("Newmark parameters (Oks et al. 2022, eqs. 42-43)").or_empty();
  c.newmark.beta = n.get<double>("beta")
                       .doc("0 < beta <= 1/2; 1/4 with gamma = 1/2: trapezoidal, undamped")
                       .greater_than(0.0)
                       .max(0.5)
                       .or_default(c.newmark.beta);
  c.newmark.gamma = n.get<double>("gamma")
                        .doc("1/2 <= gamma <= 1; above 1/2 damps high frequencies")
                        .min(0.5)
                        .max(1.0)
                        .or_default(c.newmark.gamma);
  if (!n.documenting()) {
    check_newmark_settings(c.newmark, where_of(n));
  }
  Block s = root.block("statistics")
                .doc("dynamic: mean/amplitude/frequency of each point's displacement")
                .or_empty();
  c.statistics_periods = s.get<int>("periods")
                             .doc(
                                 "number of full periods at the end of the run (detected from "
                                 "midline crossings) over which max and min are taken")
                             .min(1)
                             .or_default(1);
}

}  // namespace

SolidConfig read_solid_config(Block root, const std::filesystem::path& config_file) {
  SolidConfig c;
  c.source = config_file.string();
  c.mesh = read_mesh(root.block("mesh").doc("the solid mesh").required(), config_file);
  read_material(
      root.block("material").doc("hyperelastic material (Oks et al. 2022, eqs. 32-35)").required(),
      c);
  const auto body_force = root.get<std::vector<double>>("body_force")
                              .doc("body force per unit mass, e.g. gravity [0, -g] (default: none)")
                              .unit("m/s^2")
                              .optional();
  if (body_force) {
    root.check(body_force->size() == 2 || body_force->size() == 3, "body_force",
               "must have 2 (2D) or 3 (3D) components");
    std::copy(body_force->begin(),
              body_force->begin() + std::min<std::size_t>(3, body_force->size()),
              c.conditions.body_force.begin());
  }
  read_boundary_conditions(root, c.conditions);
  root.variant("analysis")
      .doc("static: load stepping to equilibrium; dynamic: implicit Newmark from rest")
      .branch("static", "equilibrium under the full load", [&](Block& b) { read_static(b, c); })
      .branch("dynamic", "implicit Newmark time integration from the undeformed state at rest",
              [&](Block& b) { read_dynamic(b, c); })
      .required();
  c.newton = read_newton(root.block("newton").doc("Newton-Raphson settings").or_empty());
  c.linear_solver = parse_linear_solver(
      root.get<std::string>("linear_solver")
          .doc("sparse direct solver: cholmod (LL^T, falls back to umfpack when not positive "
               "definite), umfpack (LU), sparse_lu (Eigen)")
          .one_of({"cholmod", "umfpack", "sparse_lu"})
          .or_default("cholmod"),
      where_of(root));
  c.points = read_points(root);
  Block out = root.block("output").doc("output intervals").or_empty();
  c.output.every = out.get<int>("every")
                       .doc("XDMF fields every N steps (load steps in statics); 0: final only")
                       .min(0)
                       .or_default(1);
  c.output.qoi_every =
      out.get<int>("qoi_every").doc("a qoi.csv row every N steps").min(1).or_default(1);
  for (Block& item : root.list("references")
                         .doc("reference values of summary keys: the summary gets "
                              "<key>_reference and <key>_error (relative)")
                         .or_empty()) {
    ReferenceValue r;
    r.key = item.get<std::string>("key").doc("a summary key").non_empty().required();
    r.value = item.get<double>("value").doc("its reference value").required();
    c.references.push_back(r);
  }
  c.checkpoint = fsi::common::read_checkpoint_settings(
      root.block("checkpoint")
          .doc("checkpoints for --restart, dynamic and coupled runs (docs/operations.md)")
          .or_empty());
  return c;
}

}  // namespace fsi::solid
