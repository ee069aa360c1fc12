// Reader of fluid.yaml: every key is documented here, where it is read (config_block.hpp).
#include "fsi/fluid/fluid_config.hpp"

#include <cmath>
#include <set>

#include "fsi/common/error.hpp"

namespace fsi::fluid {
namespace {

using common::config::Block;

std::string where(const Block& b) {
  return b.location() + ": " + b.path();
}

std::filesystem::path resolve(const std::filesystem::path& base, const std::string& file) {
  const std::filesystem::path p(file);
  return p.is_absolute() ? p : base / p;
}

MeshSettings read_mesh(Block b, const std::filesystem::path& base) {
  MeshSettings m;
  m.file = resolve(base, b.get<std::string>("file")
                             .doc("the scene's geometry (.geo, meshed at run time) or a mesh (.msh "
                                  "4.1), relative to this config file")
                             .non_empty()
                             .required());
  const bool geo = m.file.extension() == ".geo";
  m.size = b.get<double>("size")
               .unit("m")
               .doc(
                   "mesh size: the value of the .geo's parameter h (Parameters/h); each scene's "
                   ".geo grades its mesh from it")
               .positive()
               .optional();
  b.check(!geo || m.size.has_value() || b.documenting(), "size",
          "is required when mesh.file is a .geo (the mesh size h)");
  b.check(geo || !m.size.has_value(), "size", "only applies to a .geo mesh.file");
  m.parameters = common::read_geo_parameters(b, geo);
  return m;
}

Ramp read_ramp(std::optional<Block> b) {
  Ramp r;
  if (!b)
    return r;
  const std::string type = b->get<std::string>("type")
                               .doc(
                                   "start-up ramp: cosine (1 - cos(pi t/T))/2, as Turek–Hron; "
                                   "linear t/T")
                               .one_of({"cosine", "linear"})
                               .required();
  r.kind = type == "cosine" ? Ramp::Kind::cosine : Ramp::Kind::linear;
  r.duration = b->get<double>("duration").unit("s").doc("ramp time T").positive().required();
  return r;
}

// A time function written as one of: value (constant), table (CSV file), fourier (series).
TimeFunction read_time_function(Block b, const std::filesystem::path& base, const char* unit) {
  const int given = static_cast<int>(b.contains("value")) + static_cast<int>(b.contains("table")) +
                    static_cast<int>(b.contains("fourier"));
  b.check(given == 1, "value", "give exactly one of value, table, fourier");
  TimeFunction f = TimeFunction::constant(0.0);
  if (auto v = b.get<double>("value").unit(unit).doc("constant value").optional()) {
    f = TimeFunction::constant(*v);
  }
  const auto table = b.get<std::string>("table")
                         .doc(
                             "CSV file of (time, value) rows, linear in between; relative to this "
                             "config file")
                         .optional();
  const bool periodic = b.get<bool>("periodic")
                            .doc("table only: repeat the table with its time span")
                            .or_default(false);
  if (table && !b.documenting())
    f = TimeFunction::table_from_csv(resolve(base, *table), periodic);
  if (auto fb =
          b.block("fourier").doc("a0 + sum_k cos_k cos(2 pi k t/T) + sin_k sin(...)").optional()) {
    const double period = fb->get<double>("period").unit("s").doc("period T").positive().required();
    const double a0 = fb->get<double>("a0").unit(unit).doc("mean").or_default(0.0);
    auto c = fb->get<std::vector<double>>("cos").doc("cosine coefficients k = 1..").or_default({});
    auto s = fb->get<std::vector<double>>("sin").doc("sine coefficients k = 1..").or_default({});
    f = TimeFunction::fourier(period, a0, std::move(c), std::move(s), where(*fb));
  }
  f.with_ramp(read_ramp(b.block("ramp").doc("start-up ramp multiplying the value").optional()));
  return f;
}

void read_velocity_condition(Block& v, BoundaryConditionSpec& bc,
                             const std::filesystem::path& base) {
  const std::string profile = v.get<std::string>("profile")
                                  .doc(
                                      "uniform, or parabolic: zero on the edges of the tag's "
                                      "bounding box (axis-aligned inlets)")
                                  .one_of({"uniform", "parabolic"})
                                  .or_default("uniform");
  bc.profile = profile == "parabolic" ? VelocityProfile::parabolic : VelocityProfile::uniform;
  const bool has_value = v.contains("value"), has_flow = v.contains("flow_rate");
  v.check(has_value != has_flow || v.documenting(), "value",
          "give exactly one of value (velocity, the peak of a parabola) or flow_rate");
  if (auto q = v.block("flow_rate")
                   .doc("flow rate Q(t) through the tag (m^3/s; m^2/s in 2D): value, table or "
                        "fourier, optional ramp")
                   .optional()) {
    bc.amplitude_kind = VelocityAmplitude::flow_rate;
    bc.amplitude = read_time_function(*q, base, "m^3/s");
  }
  const auto value = v.get<double>("value")
                         .unit("m/s")
                         .doc("velocity magnitude (peak of a parabolic profile)")
                         .optional();
  // The ramp belongs to `value` (a flow_rate has its own); read it also when documenting, so
  // that the config reference lists it.
  if (value || v.documenting()) {
    const auto ramp = read_ramp(v.block("ramp").doc("start-up ramp of value").optional());
    if (value) {
      bc.amplitude = TimeFunction::constant(*value);
      bc.amplitude.with_ramp(ramp);
    }
  }
  if (auto d = v.get<std::vector<double>>("direction")
                   .doc("flow direction (normalised); default: the tag's inward normal")
                   .optional()) {
    bc.direction = *d;
  }
}

std::vector<BoundaryConditionSpec> read_boundary_conditions(Block root,
                                                            const std::filesystem::path& base) {
  std::vector<BoundaryConditionSpec> out;
  std::set<std::string> tags;
  for (Block& b : root.list("boundary_conditions")
                      .doc("one condition per boundary tag (Gmsh physical group)")
                      .non_empty()
                      .required()) {
    BoundaryConditionSpec bc;
    bc.where = where(b);
    bc.tag = b.get<std::string>("tag").doc("boundary physical-group name").non_empty().required();
    b.check(tags.insert(bc.tag).second, "tag",
            "'" + bc.tag + "' already has a condition: one condition per tag");
    const std::string type =
        b.variant("type")
            .doc("kind of condition")
            .branch("no_slip", "u = 0", [&](Block&) { bc.type = BoundaryType::no_slip; })
            .branch("velocity", "prescribed velocity or flow rate",
                    [&](Block& v) {
                      bc.type = BoundaryType::velocity;
                      read_velocity_condition(v, bc, base);
                    })
            .branch("slip", "u.n = 0, free tangential traction (symmetry)",
                    [&](Block&) { bc.type = BoundaryType::slip; })
            .branch("traction_free", "do-nothing outlet, (nu grad u - p I) n = 0",
                    [&](Block&) { bc.type = BoundaryType::traction_free; })
            .branch("pressure", "outlet at pressure p_out(t)",
                    [&](Block& p) {
                      bc.type = BoundaryType::pressure;
                      bc.amplitude = read_time_function(p, base, "Pa");
                    })
            .required();
    (void)type;
    out.push_back(std::move(bc));
  }
  return out;
}

ButcherTableau read_tableau(Block t) {
  const bool custom = t.contains("tableau");
  std::string names;
  for (const auto& n : tableau_names()) names += (names.empty() ? "" : ", ") + n;
  const std::string scheme =
      t.get<std::string>("scheme")
          .doc("explicit Runge–Kutta scheme: " + names + " (or give tableau)")
          .one_of(tableau_names())
          .or_default("ssp_rk3");
  if (auto b = t.block("tableau").doc("a custom explicit Butcher tableau").optional()) {
    t.check(!t.contains("scheme"), "scheme", "give either scheme or tableau, not both");
    auto a = b->get<std::vector<double>>("a").doc("s x s matrix, row-major").required();
    auto w = b->get<std::vector<double>>("b").doc("weights b_i").required();
    auto c = b->get<std::vector<double>>("c").doc("nodes c_i = sum_j a_ij").required();
    const int order = b->get<int>("order").doc("order of accuracy").min(1).max(8).required();
    if (b->documenting())
      return named_tableau(scheme);
    return make_tableau("custom", order, std::move(a), std::move(w), std::move(c), where(*b));
  }
  (void)custom;
  return named_tableau(scheme);
}

TimeSettings read_time(Block t) {
  TimeSettings s;
  s.tableau = read_tableau(t);
  s.dt = t.get<double>("dt")
             .unit("s")
             .doc("fixed time step; omit for an adaptive step")
             .positive()
             .optional();
  s.safety =
      t.get<double>("safety")
          .doc(
              "adaptive step = safety x the estimated stable step (also the threshold of the "
              "start-up warning for a fixed dt)")
          .greater_than(0)
          .max(10)
          .or_default(0.8);
  s.dt_max = t.get<double>("dt_max")
                 .unit("s")
                 .doc("adaptive: largest step (0: none)")
                 .non_negative()
                 .or_default(0.0);
  s.end_time = t.get<double>("end_time").unit("s").doc("simulated end time").positive().required();
  s.max_steps =
      t.get<int>("max_steps").doc("stop after this many steps (0: no limit)").min(0).or_default(0);
  return s;
}

PressureSolverSettings read_pressure(Block p) {
  PressureSolverSettings s;
  const std::string type = p.get<std::string>("type")
                               .doc(
                                   "direct: CHOLMOD Cholesky factored once on rank 0; amg_cg: "
                                   "hypre BoomerAMG-preconditioned CG, distributed")
                               .one_of({"direct", "amg_cg"})
                               .or_default("direct");
  s.type = type == "direct" ? PressureSolverType::direct : PressureSolverType::amg_cg;
  s.supernodal = p.get<bool>("supernodal")
                     .doc(
                         "direct: CHOLMOD's supernodal factor (faster set-up, slower solves on "
                         "small meshes) instead of the simplicial one")
                     .or_default(false);
  s.tolerance = p.get<double>("tolerance")
                    .doc("amg_cg: relative residual ||r||/||b||")
                    .positive()
                    .less_than(1)
                    .or_default(1e-10);
  s.max_iterations =
      p.get<int>("max_iterations").doc("amg_cg: iteration limit").min(1).or_default(500);
  s.log_every_solve =
      p.get<bool>("log_every_solve").doc("amg_cg: log every solve").or_default(false);
  return s;
}

QuantitySettings read_quantities(Block q, int dim_hint) {
  QuantitySettings s;
  for (Block& f :
       q.list("forces").doc("forces on unions of no-slip tags (reaction form)").or_empty()) {
    ForceSettings fs;
    fs.name = f.get<std::string>("name")
                  .doc("name of the force (column prefix when several)")
                  .non_empty()
                  .required();
    fs.boundaries = f.get<std::vector<std::string>>("boundaries")
                        .doc("boundary tags of the body")
                        .non_empty()
                        .required();
    fs.reference_velocity = f.get<double>("reference_velocity")
                                .unit("m/s")
                                .doc("U of c = 2F/(rho U^2 L) or c = 2F/(rho U^2 A)")
                                .positive()
                                .optional();
    fs.reference_length = f.get<double>("reference_length")
                              .unit("m")
                              .doc(
                                  "L of c = 2F/(rho U^2 L): D in 2D (forces per unit depth); "
                                  "not with reference_area")
                              .positive()
                              .optional();
    fs.reference_area = f.get<double>("reference_area")
                            .unit("m^2")
                            .doc(
                                "A of c = 2F/(rho U^2 A): the projected area D H of a 3D body; "
                                "not with reference_length")
                            .positive()
                            .optional();
    fs.drag_direction =
        f.get<std::vector<double>>("drag_direction").doc("unit drag direction").or_default({});
    fs.lift_direction =
        f.get<std::vector<double>>("lift_direction").doc("unit lift direction").or_default({});
    f.check(!(fs.reference_length && fs.reference_area), "reference_area",
            "and reference_length exclude each other (a length in 2D, an area in 3D)");
    const bool has_measure = fs.reference_length || fs.reference_area;
    f.check(!fs.reference_velocity || has_measure, "reference_velocity",
            "needs a reference_length (2D) or reference_area (3D) for the coefficients");
    f.check(fs.reference_velocity || !has_measure,
            fs.reference_length ? "reference_length" : "reference_area",
            "needs a reference_velocity for the coefficients");
    s.forces.push_back(std::move(fs));
  }
  (void)dim_hint;
  std::set<std::string> probe_names;
  for (Block& p : q.list("probes").doc("pressure probes at fixed points").or_empty()) {
    ProbeSettings ps;
    ps.name = p.get<std::string>("name").doc("probe name (column p_<name>)").non_empty().required();
    ps.x =
        p.get<std::vector<double>>("x").unit("m").doc("point coordinates").non_empty().required();
    p.check(probe_names.insert(ps.name).second, "name", "'" + ps.name + "' is used twice");
    s.probes.push_back(std::move(ps));
  }
  if (auto dp = q.get<std::vector<std::string>>("pressure_difference")
                    .doc("two probe names [a, b]: pressure_difference = p(a) - p(b)")
                    .size(2)
                    .optional()) {
    for (const auto& name : *dp) {
      q.check(probe_names.count(name) > 0, "pressure_difference",
              "names probe '" + name + "', which is not in quantities.probes");
    }
    s.pressure_difference = std::make_pair((*dp)[0], (*dp)[1]);
  }
  for (Block& r : q.list("references").doc("benchmark values of summary keys").or_empty()) {
    s.references.emplace_back(
        r.get<std::string>("key").doc("summary key, e.g. drag_coefficient").non_empty().required(),
        r.get<double>("value").doc("reference value").required());
  }
  if (auto a = q.block("analysis")
                   .doc("what the summary reports: steady values or periodic statistics")
                   .optional()) {
    const std::string type =
        a->get<std::string>("type")
            .doc("steady: final values; periodic: statistics over settled periods")
            .one_of({"steady", "periodic"})
            .required();
    s.analysis = type == "steady" ? AnalysisKind::steady : AnalysisKind::periodic;
    if (s.analysis == AnalysisKind::periodic || a->documenting()) {  // documented: listed
      s.analysis_signal = a->get<std::string>("signal")
                              .doc("qoi column whose upward mean crossings define the period")
                              .non_empty()
                              .required();
      s.analysis_periods =
          a->get<int>("periods").doc("settled periods averaged").min(1).or_default(3);
      s.analysis_tolerance =
          a->get<double>("tolerance")
              .doc("relative spread of period and extrema that counts as settled")
              .positive()
              .or_default(0.005);
    }
  }
  return s;
}

}  // namespace

FluidConfig read_fluid_config(Block root, const std::filesystem::path& config_file) {
  const std::filesystem::path base = config_file.parent_path();
  FluidConfig c;
  c.source = config_file.string();
  c.mesh = read_mesh(root.block("mesh").doc("the fluid mesh").required(), base);
  Block f = root.block("fluid").doc("fluid properties").required();
  c.fluid.density =
      f.get<double>("density").unit("kg/m^3").doc("density rho").positive().required();
  c.fluid.kinematic_viscosity = f.get<double>("kinematic_viscosity")
                                    .unit("m^2/s")
                                    .doc("kinematic viscosity nu")
                                    .positive()
                                    .required();
  const std::string form =
      f.get<std::string>("viscous_form")
          .doc(
              "laplacian: nu (grad u, grad v) (Oks et al. 2022, eq. 6, DFG do-nothing "
              "outlet); symmetric: 2 nu (eps(u), eps(v))")
          .one_of({"laplacian", "symmetric"})
          .or_default("laplacian");
  c.viscous_form = form == "laplacian" ? ViscousForm::laplacian : ViscousForm::symmetric;
  const std::string convection =
      f.get<std::string>("convection")
          .doc(
              "emac: the EMAC convective term (Oks et al. 2022, eq. 7); none: "
              "Stokes flow")
          .one_of({"emac", "none"})
          .or_default("emac");
  c.convection = convection == "emac" ? ConvectionForm::emac : ConvectionForm::none;
  c.initial_velocity = root.get<std::vector<double>>("initial_velocity")
                           .unit("m/s")
                           .doc("uniform initial velocity (default zero)")
                           .or_default({});
  c.boundary_conditions = read_boundary_conditions(root, base);
  c.time = read_time(root.block("time").doc("time stepping").required());
  c.pressure =
      read_pressure(root.block("pressure_solver").doc("pressure Poisson solver").or_empty());
  Block o = root.block("output").doc("output files").or_empty();
  c.output.every = o.get<int>("every")
                       .doc(
                           "XDMF output every N steps, and of the initial and the final state "
                           "(0: those two only)")
                       .min(0)
                       .or_default(0);
  c.output.qoi_every =
      o.get<int>("qoi_every").doc("a qoi.csv row every N steps").min(1).or_default(1);
  c.output.vorticity =
      o.get<bool>("vorticity").doc("add the vorticity to the XDMF output").or_default(false);
  c.quantities =
      read_quantities(root.block("quantities").doc("quantities of interest").or_empty(), 0);
  Block s = root.block("stability").doc("instability detection").or_empty();
  c.stability.max_speed =
      s.get<double>("max_speed")
          .unit("m/s")
          .doc("stop when max |u| exceeds this (0: 100 x the largest boundary speed)")
          .non_negative()
          .or_default(0.0);
  c.stability.max_kinetic_energy =
      s.get<double>("max_kinetic_energy")
          .unit("m^5/s^2 (m^4/s^2 in 2D)")
          .doc("stop when 1/2 int |u|^2 exceeds this (0: 1/2 |Omega| max_speed^2 / 100)")
          .non_negative()
          .or_default(0.0);
  c.checkpoint = common::read_checkpoint_settings(
      root.block("checkpoint").doc("checkpoints for --restart (docs/operations.md)").or_empty());
  return c;
}

}  // namespace fsi::fluid
