// The standalone fluid program: config -> mesh -> solver -> outputs (see fluid_program.hpp).
#include "fsi/fluid/fluid_program.hpp"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "fsi/common/config.hpp"
#include "fsi/common/distributed_mesh.hpp"
#include "fsi/common/error.hpp"
#include "fsi/common/gmsh_mesher.hpp"
#include "fsi/common/log.hpp"
#include "fsi/common/mesh.hpp"
#include "fsi/common/mpi_utils.hpp"
#include "fsi/common/progress.hpp"
#include "fsi/common/qoi_writer.hpp"
#include "fsi/common/reductions.hpp"
#include "fsi/common/run_directory.hpp"
#include "fsi/common/run_guard.hpp"
#include "fsi/common/summary_writer.hpp"
#include "fsi/common/timer.hpp"
#include "fsi/common/xdmf_writer.hpp"
#include "fsi/fluid/fluid_checkpoint.hpp"
#include "fsi/fluid/fluid_config.hpp"
#include "fsi/fluid/fluid_quantities.hpp"
#include "fsi/fluid/fluid_solver.hpp"
#include "fsi/fluid/stability_monitor.hpp"

namespace fsi::fluid {

const char* const kFluidProgramDescription =
    "Incompressible Navier-Stokes on P1/P1 triangles or tetrahedra: explicit Runge-Kutta with a "
    "fractional-step projection at every stage (Oks et al. 2022, section 2.1). Runs a scene alone "
    "as a CFD code and writes fluid.xdmf, qoi.csv and summary.yaml into the run directory.";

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

// Peak resident set of this process (VmHWM of /proc/self/status), MB; 0 where unavailable.
double peak_resident_megabytes() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("VmHWM:", 0) == 0)
      return std::stod(line.substr(6)) / 1024.0;  // kB
  }
  return 0.0;
}

// 1. The config, read and checked completely before anything is computed; the run directory
// holds it as resolved.
common::RunDirectory create_run_directory(const common::cli::Options& options, MPI_Comm comm,
                                          const std::vector<std::string>& command_line,
                                          const common::config::Document& doc) {
  const auto dir =
      options.output_dir.value_or(common::default_output_directory(options.config_file));
  auto run = common::RunDirectory::create(comm, dir,
                                          {.program = "fluid",
                                           .force = options.force,
                                           .config_file = options.config_file,
                                           .command_line = command_line});
  if (common::comm_rank(comm) == 0)
    run.write_file("config.resolved.yaml", doc.resolved_yaml());
  info("config ", options.config_file.string(), " resolved:\n", doc.resolved_yaml());
  return run;
}

// 2. Mesh: the scene's .geo at mesh.size (meshed on rank 0 into the run directory) or a .msh.
common::DistributedMesh load_fluid_mesh(const FluidConfig& config, const common::RunDirectory& run,
                                        MPI_Comm comm, common::Timers& timers) {
  common::DistributedMesh mesh;
  {
    common::ScopedTimer t(timers, "mesh");
    const common::Mesh global = common::load_mesh(
        common::config_mesh_spec(config.mesh.file, config.mesh.size, config.mesh.parameters,
                                 /*order=*/1, run.path()),
        comm);
    // Every rank holds the whole mesh here, so every rank throws the same error (collective).
    common::check_cell_orientation(global);
    mesh = common::distribute(global, comm);
  }
  info("mesh ", mesh.local.source, ": ", mesh.num_global_nodes, " nodes, ", mesh.num_global_cells,
       " cells (", common::cell_type_name(mesh.local.cell_type), "), ", common::comm_size(comm),
       " rank(s)");
  return mesh;
}

// 3. What the solver was set up with, and the time step it will take against its limit.
void log_solver_and_time_step(const FluidSolver& solver, const FluidConfig& config) {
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
}

// The steps this run took (a restart resumes at first_step).
struct StepSizes {
  std::int64_t first_step = 0;
  double min = HUGE_VAL, max = 0, sum = 0;
};

// What the time loop advances and writes, set up before the first step.
struct TimeLoop {
  const FluidConfig& config;
  FluidSolver& solver;
  common::Timers& timers;
  common::RunGuard& guard;
  StabilityMonitor& monitor;
  FluidQuantities& quantities;
  common::QoiWriter& qoi;
  common::XdmfWriter& fields;
};

// A fixed step runs ceil(end_time / dt) steps (the last may pass end_time); adaptive: -1.
std::int64_t fixed_step_count(const TimeSettings& time) {
  return time.dt ? static_cast<std::int64_t>(std::ceil(time.end_time / *time.dt - 1e-9)) : -1;
}

// The run ends at time.max_steps, after the fixed step count, or at the first adaptive step at or
// past end_time.
bool reached_end(const FluidSolver& solver, const TimeSettings& time) {
  if (time.max_steps > 0 && solver.steps() >= time.max_steps)
    return true;
  const std::int64_t fixed_steps = fixed_step_count(time);
  if (fixed_steps >= 0)
    return solver.steps() >= fixed_steps;
  return solver.time() >= time.end_time * (1 - 1e-12);
}

// One step: advance, check and record, write the fields when due; last, the checkpoint and the
// stop decision, so that a checkpoint holds a state whose outputs are written.
void advance_one_step(TimeLoop& loop, StepSizes& sizes) {
  FluidSolver& solver = loop.solver;
  {
    common::ScopedTimer t(loop.timers, "time step");
    const double dt = choose_dt(solver, loop.config.time);
    solver.step(dt);
    sizes.min = std::min(sizes.min, dt);
    sizes.max = std::max(sizes.max, dt);
    sizes.sum += dt;
  }
  {
    common::ScopedTimer t(loop.timers, "checks and quantities");
    loop.monitor.check(solver);  // throws with a diagnosis before this step's output
    const auto& row = loop.quantities.record(solver);
    if (solver.steps() % loop.config.output.qoi_every == 0)
      loop.qoi.write_row(row);
  }
  const OutputSettings& output = loop.config.output;
  if (output.every > 0 && solver.steps() % output.every == 0) {
    common::ScopedTimer t(loop.timers, "output");
    write_fields(loop.fields, solver, output.vorticity);
  }
}

void checkpoint_or_stop(TimeLoop& loop) {
  FluidSolver& solver = loop.solver;
  const common::RunGuard::Decision decision = loop.guard.after_step(solver.steps());
  if (decision.checkpoint) {
    common::ScopedTimer t(loop.timers, "checkpoint");
    common::CheckpointWriter w = loop.guard.begin_checkpoint(solver.steps(), solver.time());
    write_fluid_state(w, solver);
    loop.guard.commit_checkpoint(w);
  }
  if (decision.stop) {
    loop.fields.close();
    loop.guard.stop(decision.stop, solver.steps(), solver.time());  // throws RunStopped
  }
}

// 4. Time loop, then the final state's fields (unless the last step wrote them).
StepSizes run_time_loop(TimeLoop& loop, MPI_Comm comm, bool restarted) {
  FluidSolver& solver = loop.solver;
  const TimeSettings& time = loop.config.time;
  FSI_CHECK(!restarted || !reached_end(solver, time),
            "--restart: the checkpoint is at step "
                << solver.steps() << ", t = " << solver.time()
                << " s, the end of this run (time.end_time = " << time.end_time
                << " s, time.max_steps = " << time.max_steps
                << "): raise time.end_time (or time.max_steps) to run on");
  common::Progress progress(comm, {.label = "fluid",
                                   .t_start = solver.time(),
                                   .t_end = time.end_time,
                                   .step_start = solver.steps()});
  StepSizes sizes{.first_step = solver.steps()};
  while (!reached_end(solver, time)) {
    advance_one_step(loop, sizes);
    progress.update(solver.steps(), solver.time());
    checkpoint_or_stop(loop);
  }
  progress.finish(solver.steps(), solver.time());
  const OutputSettings& output = loop.config.output;
  if (output.every == 0 || solver.steps() % output.every != 0) {
    write_fields(loop.fields, solver, output.vorticity);
  }
  loop.fields.close();
  return sizes;
}

// 5a. The run: scene, quantities, steps and sizes, mesh, scheme and the pressure solver's work.
void summarise_run(common::SummaryWriter& summary, const TimeLoop& loop,
                   const common::RunDirectory& run, const StepSizes& sizes,
                   const common::DistributedMesh& mesh, int ranks) {
  const FluidSolver& solver = loop.solver;
  summary.set("scene", run.path().filename().string());
  for (const auto& [key, value] : loop.quantities.summary()) summary.set(key, value);
  summary.set("wall_time_s", loop.timers.wall_s());
  summary.set("steps", solver.steps());
  summary.set("end_time", solver.time());
  const std::int64_t taken = solver.steps() - sizes.first_step;  // by this run (a restart resumes)
  summary.set("dt", taken > 0 ? sizes.sum / static_cast<double>(taken) : 0.0);
  summary.set("dt_min", taken > 0 ? sizes.min : 0.0);
  summary.set("dt_max", sizes.max);
  summary.set("nodes", mesh.num_global_nodes);
  summary.set("cells", mesh.num_global_cells);
  summary.set("ranks", ranks);
  summary.set("scheme", loop.config.time.tableau.name);
  summary.set("pressure_solver",
              loop.config.pressure.type == PressureSolverType::direct ? "direct" : "amg_cg");
  const auto& stats = solver.pressure_system().solver().stats();
  summary.set("pressure_solves", stats.solves);
  summary.set("pressure_iterations_mean",
              stats.solves > 0 ? static_cast<double>(stats.total_iterations) / stats.solves : 0.0);
  summary.set("pressure_iterations_max", stats.max_iterations);
  summary.set("pressure_residual_max", stats.max_relative_residual);
  summary.set("pressure_setup_s", stats.setup_seconds);
}

// 5b. Speed: the time step and its parts from the timers (maximum over ranks), peak memory.
// @note Collective over comm.
void summarise_speed(common::SummaryWriter& summary, const common::Timers& timers,
                     const FluidSolver& solver, const common::DistributedMesh& mesh,
                     MPI_Comm comm) {
  const auto rows = timers.rows(comm);
  auto total = [&](const std::string& path) {
    for (const auto& row : rows) {
      if (row.path == path)
        return row.total_s;
    }
    return 0.0;
  };
  const double step_s = total("time step");
  const std::int64_t node_steps = solver.steps() * mesh.num_global_nodes;
  summary.set("us_per_step_per_node", node_steps > 0 ? 1e6 * step_s / node_steps : 0.0);
  if (step_s > 0) {
    summary.set("pressure_solve_share", total("time step/pressure solve") / step_s);
    summary.set(
        "assembly_share",
        (total("time step/momentum assembly") + total("time step/projection assembly")) / step_s);
    summary.set("halo_exchange_share", total("time step/halo exchange") / step_s);
  }
  const double peak_mb = common::global_sum(comm, peak_resident_megabytes());
  summary.set("peak_memory_mb", peak_mb);
  summary.set("bytes_per_node", 1e6 * peak_mb / static_cast<double>(mesh.num_global_nodes));
}

}  // namespace

int run_fluid_program(const common::cli::Options& options, MPI_Comm comm,
                      const std::vector<std::string>& command_line) {
  common::Timers timers;
  const auto doc = common::config::Document::from_file(options.config_file, options.overrides);
  const FluidConfig config = common::config::read(doc, "fluid", [&](common::config::Block& root) {
    return read_fluid_config(root, options.config_file);
  });
  const auto run = create_run_directory(options, comm, command_line, doc);
  const common::DistributedMesh mesh = load_fluid_mesh(config, run, comm, timers);

  FluidSolver solver(mesh, config, &timers);
  log_solver_and_time_step(solver, config);
  // Checkpoints and the stop signals; a restart resumes the state before any output is written.
  const std::string config_hash = common::config_fingerprint(doc.resolved_yaml());
  common::RunGuard guard(comm, config.checkpoint, run.path(),
                         {.program = "fluid", .config_hash = config_hash});
  if (options.restart_dir)
    restore_fluid_state(*options.restart_dir, config_hash, solver);
  StabilityMonitor monitor(solver, config.stability);
  info("stability bounds: max |u| ", monitor.max_speed(), " m/s, max kinetic energy ",
       monitor.max_kinetic_energy());
  FluidQuantities quantities(solver, config.quantities);
  common::QoiWriter qoi(comm, run.path() / "qoi.csv", quantities.columns());
  common::XdmfWriter fields(mesh, run.path(), "fluid");
  write_fields(fields, solver, config.output.vorticity);

  TimeLoop loop{config, solver, timers, guard, monitor, quantities, qoi, fields};
  const StepSizes sizes = run_time_loop(loop, comm, options.restart_dir.has_value());

  common::SummaryWriter summary;
  summarise_run(summary, loop, run, sizes, mesh, common::comm_size(comm));
  summarise_speed(summary, timers, solver, mesh, comm);
  summary.write(comm, run.path() / "summary.yaml");
  for (const auto& line : quantities.report_lines()) info(line);
  info("wrote ", (run.path() / "summary.yaml").string(), ", qoi.csv, fluid.xdmf");
  info("timings:\n", timers.table(comm));
  return 0;
}

}  // namespace fsi::fluid
