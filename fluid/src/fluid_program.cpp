// The standalone fluid program: config -> mesh -> solver -> outputs (see fluid_program.hpp).
#include "fsi/fluid/fluid_program.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "fsi/common/config.hpp"
#include "fsi/common/distributed_mesh.hpp"
#include "fsi/common/error.hpp"
#include "fsi/common/gmsh_mesher.hpp"
#include "fsi/common/log.hpp"
#include "fsi/common/mpi_utils.hpp"
#include "fsi/common/progress.hpp"
#include "fsi/common/qoi_writer.hpp"
#include "fsi/common/run_directory.hpp"
#include "fsi/common/summary_writer.hpp"
#include "fsi/common/timer.hpp"
#include "fsi/common/xdmf_writer.hpp"
#include "fsi/fluid/fluid_config.hpp"
#include "fsi/fluid/fluid_quantities.hpp"
#include "fsi/fluid/fluid_solver.hpp"
#include "fsi/fluid/stability_monitor.hpp"

namespace fsi::fluid {

const char* const kFluidProgramDescription =
    "Incompressible Navier-Stokes on P1/P1 triangles or tetrahedra: explicit Runge-Kutta with a "
    "fractional-step projection at every stage (Oks et al. 2022, section 2.1). Runs a scene alone "
    "as a CFD code and writes fluid.xdmf, qoi.csv and summary.yaml into the run directory.";

common::config::Schema fluid_config_schema() {
  return {"fluid", "fluid.yaml: the Navier-Stokes solver (fluid program)",
          [](common::config::Block& root) { (void)read_fluid_config(root, "fluid.yaml"); }};
}

namespace {

using common::log::info;

// Writes the XDMF fields of the current state.
void write_fields(common::XdmfWriter& out, const FluidSolver& solver, bool vorticity) {
  out.begin_step(solver.time());
  out.write_node_field("velocity", solver.velocity(), solver.dim());
  out.write_node_field("pressure", solver.pressure(), 1);
  if (vorticity)
    out.write_node_field("vorticity", solver.vorticity(), solver.dim() == 2 ? 1 : 3);
  out.end_step();
}

void log_step_limit(const char* what, const StepLimit& limit, const ButcherTableau& tableau) {
  std::ostringstream where;
  for (std::size_t k = 0; k < limit.worst_position.size(); ++k) {
    where << (k ? ", " : "") << limit.worst_position[k];
  }
  info("time step limit (", what, ", ", tableau.name, "): convective ", limit.convective,
       " s, viscous ", limit.viscous, " s, combined ", limit.combined, " s (set at node ",
       limit.worst_node, ", x = (", where.str(), "))");
}

// The step is never shortened to land on end_time: the steady state of the full-pressure
// projection depends on dt (docs/fluid.md), so a short last step would change the final forces.
// The run ends at the first step at or past end_time.
double choose_dt(const FluidSolver& solver, const TimeSettings& time) {
  if (time.dt)
    return *time.dt;
  double dt = time.safety * solver.stable_step().combined;
  if (time.dt_max > 0)
    dt = std::min(dt, time.dt_max);
  return dt;
}

}  // namespace

int run_fluid_program(const common::cli::Options& options, MPI_Comm comm,
                      const std::vector<std::string>& command_line) {
  common::Timers timers;
  const int ranks = common::comm_size(comm);

  // 1. The config, read and checked completely before anything is computed.
  const auto doc = common::config::Document::from_file(options.config_file, options.overrides);
  const FluidConfig config = common::config::read(doc, "fluid", [&](common::config::Block& root) {
    return read_fluid_config(root, options.config_file);
  });
  const auto dir =
      options.output_dir.value_or(common::default_output_directory(options.config_file));
  const auto run = common::RunDirectory::create(comm, dir,
                                                {.program = "fluid",
                                                 .force = options.force,
                                                 .config_file = options.config_file,
                                                 .command_line = command_line});
  if (common::comm_rank(comm) == 0)
    run.write_file("config.resolved.yaml", doc.resolved_yaml());
  info("config ", options.config_file.string(), " resolved:\n", doc.resolved_yaml());

  // 2. Mesh: the scene's .geo at mesh.size (meshed on rank 0 into the run directory) or a .msh.
  common::DistributedMesh mesh;
  {
    common::ScopedTimer t(timers, "mesh");
    common::MeshSpec spec;
    spec.file = config.mesh.file;
    if (config.mesh.size)
      spec.parameters["h"] = *config.mesh.size;
    spec.output_dir = run.path();
    const common::Mesh global = common::load_mesh(spec, comm);
    mesh = common::distribute(global, comm);
  }
  const std::int64_t cells = mesh.num_global_cells;
  info("mesh ", mesh.local.source, ": ", mesh.num_global_nodes, " nodes, ", cells, " cells (",
       common::cell_type_name(mesh.local.cell_type), "), ", ranks, " rank(s)");

  // 3. Solver, quantities, outputs.
  FluidSolver solver(mesh, config, &timers);
  info("scheme ", config.time.tableau.name, " (", config.time.tableau.stages, " stages, order ",
       config.time.tableau.order, "); pressure solver ",
       solver.pressure_system().solver().description(), ", set up in ",
       solver.pressure_system().solver().stats().setup_seconds, " s",
       solver.pressure_system().pinned() ? " (no outlet: pressure pinned at one node)" : "");
  const double speed = std::max(solver.boundary_state().max_boundary_speed(), 1e-300);
  const StepLimit start = solver.stable_step_for_speed(speed);
  log_step_limit(("uniform |u| = " + std::to_string(speed) + " m/s").c_str(), start,
                 config.time.tableau);
  if (config.time.dt) {
    info("time step: fixed dt = ", *config.time.dt, " s = ", *config.time.dt / start.combined,
         " x the estimated limit");
    if (*config.time.dt > config.time.safety * start.combined) {
      common::log::warning("time.dt = ", *config.time.dt,
                           " s is above time.safety x the estimated "
                           "stable step (",
                           config.time.safety * start.combined, " s): the run may become unstable");
    }
  } else {
    info("time step: adaptive, safety ", config.time.safety, " x the current limit");
  }
  StabilityMonitor monitor(solver, config.stability);
  info("stability bounds: max |u| ", monitor.max_speed(), " m/s, max kinetic energy ",
       monitor.max_kinetic_energy());
  FluidQuantities quantities(solver, config.quantities);
  common::QoiWriter qoi(comm, run.path() / "qoi.csv", quantities.columns());
  common::XdmfWriter fields(mesh, run.path(), "fluid");
  write_fields(fields, solver, config.output.vorticity);

  // 4. Time loop.
  const double t_end = config.time.end_time;
  const std::int64_t fixed_steps =
      config.time.dt ? static_cast<std::int64_t>(std::ceil(t_end / *config.time.dt - 1e-9)) : -1;
  common::Progress progress(comm, {.label = "fluid", .t_start = 0.0, .t_end = t_end});
  double dt_min = HUGE_VAL, dt_max = 0, dt_sum = 0;
  auto done = [&] {
    if (config.time.max_steps > 0 && solver.steps() >= config.time.max_steps)
      return true;
    if (fixed_steps >= 0)
      return solver.steps() >= fixed_steps;
    return solver.time() >= t_end * (1 - 1e-12);
  };
  while (!done()) {
    {
      common::ScopedTimer t(timers, "time step");
      const double dt = choose_dt(solver, config.time);
      solver.step(dt);
      dt_min = std::min(dt_min, dt);
      dt_max = std::max(dt_max, dt);
      dt_sum += dt;
    }
    {
      common::ScopedTimer t(timers, "checks and quantities");
      monitor.check(solver);  // throws with a diagnosis before this step's output
      const auto& row = quantities.record(solver);
      if (solver.steps() % config.output.qoi_every == 0)
        qoi.write_row(row);
    }
    if (config.output.every > 0 && solver.steps() % config.output.every == 0) {
      common::ScopedTimer t(timers, "output");
      write_fields(fields, solver, config.output.vorticity);
    }
    progress.update(solver.steps(), solver.time());
  }
  progress.finish(solver.steps(), solver.time());
  if (config.output.every == 0 || solver.steps() % config.output.every != 0) {
    write_fields(fields, solver, config.output.vorticity);
  }
  fields.close();

  // 5. Summary.
  common::SummaryWriter summary;
  summary.set("scene", run.path().filename().string());
  for (const auto& [key, value] : quantities.summary()) summary.set(key, value);
  summary.set("wall_time_s", timers.wall_s());
  summary.set("steps", solver.steps());
  summary.set("end_time", solver.time());
  summary.set("dt", solver.steps() > 0 ? dt_sum / static_cast<double>(solver.steps()) : 0.0);
  summary.set("dt_min", solver.steps() > 0 ? dt_min : 0.0);
  summary.set("dt_max", dt_max);
  summary.set("nodes", mesh.num_global_nodes);
  summary.set("cells", cells);
  summary.set("ranks", ranks);
  summary.set("scheme", config.time.tableau.name);
  summary.set("pressure_solver",
              config.pressure.type == PressureSolverType::direct ? "direct" : "amg_cg");
  const auto& stats = solver.pressure_system().solver().stats();
  summary.set("pressure_solves", stats.solves);
  summary.set("pressure_iterations_mean",
              stats.solves > 0 ? static_cast<double>(stats.total_iterations) / stats.solves : 0.0);
  summary.set("pressure_iterations_max", stats.max_iterations);
  summary.set("pressure_residual_max", stats.max_relative_residual);
  summary.set("pressure_setup_s", stats.setup_seconds);
  const std::int64_t node_steps = solver.steps() * mesh.num_global_nodes;
  summary.set("us_per_step_per_node", node_steps > 0 ? 1e6 * timers.wall_s() / node_steps : 0.0);
  summary.write(comm, run.path() / "summary.yaml");
  for (const auto& line : quantities.report_lines()) info(line);
  info("wrote ", (run.path() / "summary.yaml").string(), ", qoi.csv, fluid.xdmf");
  info("timings:\n", timers.table(comm));
  return 0;
}

}  // namespace fsi::fluid
