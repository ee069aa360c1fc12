// The standalone solid program: config -> mesh -> model -> static or dynamic solve -> outputs.
#include "fsi/solid/solid_run.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <optional>
#include <sstream>

#include "fsi/common/config.hpp"
#include "fsi/common/error.hpp"
#include "fsi/common/gmsh_mesher.hpp"
#include "fsi/common/log.hpp"
#include "fsi/common/mpi_utils.hpp"
#include "fsi/common/progress.hpp"
#include "fsi/common/run_directory.hpp"
#include "fsi/common/run_guard.hpp"
#include "fsi/common/summary_writer.hpp"
#include "fsi/common/timer.hpp"
#include "fsi/solid/coupled_solid_settings.hpp"
#include "fsi/solid/newmark.hpp"
#include "fsi/solid/periodic_statistics.hpp"
#include "fsi/solid/solid_checkpoint.hpp"
#include "fsi/solid/solid_config.hpp"
#include "fsi/solid/solid_model.hpp"
#include "fsi/solid/static_solver.hpp"
#include "solid_output.hpp"

namespace fsi::solid {
namespace {

using fsi::common::ScopedTimer;

const char* kAxes[3] = {"x", "y", "z"};

/// Everything a run needs once the model exists.
struct Run {
  MPI_Comm comm;
  const SolidConfig& config;
  const SolidModel& model;
  detail::SolidOutput& output;
  fsi::common::Timers& timers;
  fsi::common::SummaryWriter& summary;
  std::vector<double> d;  ///< final (or last good) displacement
  long steps = 0;
  long newton_total = 0;
  int newton_max = 0;
  int newton_last = 0;
  std::map<std::string, double> results;  ///< the physical results, for the references
  const fsi::common::RunDirectory& run_dir;
  std::optional<std::filesystem::path> restart;  ///< --restart PATH (dynamic runs)
  std::string config_hash;                       ///< of the resolved config, for checkpoints

  void set_result(const std::string& key, double value) {
    summary.set(key, value);
    results[key] = value;
  }
};

void record_newton(Run& run, const NewtonReport& report) {
  ++run.steps;
  run.newton_total += report.iterations;
  run.newton_max = std::max(run.newton_max, report.iterations);
  run.newton_last = report.iterations;
}

void run_static(Run& run) {
  std::vector<double> extra(2);
  run.output.write_qoi(0.0, run.d, std::vector<double>{0.0, 0.0});
  const LoadStepCallback on_step = [&](int step, double factor, std::span<const double> d,
                                       const NewtonReport& report) {
    record_newton(run, report);
    std::copy(d.begin(), d.end(), run.d.begin());
    extra = {run.model.strain_energy(d), static_cast<double>(report.iterations)};
    run.output.write_qoi(factor, d, extra);
    const bool last = factor >= 1.0 - 1e-12;
    if ((run.config.output.every > 0 && step % run.config.output.every == 0) || last) {
      ScopedTimer t(run.timers, "output");
      run.output.write_fields(factor, d, {});
    }
  };
  ScopedTimer t(run.timers, "load steps");
  std::vector<double> d = run.d;
  const StaticReport report = solve_static(run.model, run.config.load_stepping, run.config.newton,
                                           run.config.linear_solver, d, on_step, &run.timers);
  run.summary.set("load_step_cuts", report.cuts);
  for (std::size_t p = 0; p < run.output.points().size(); ++p) {
    const std::vector<double> u = run.output.point_displacement(p, run.d);
    for (int k = 0; k < run.model.dim(); ++k) {
      run.set_result(run.output.points()[p].name + "_displacement_" + kAxes[k], u[k]);
    }
  }
}

void dynamic_statistics(Run& run) {
  bool all_valid = true;
  for (std::size_t p = 0; p < run.output.points().size(); ++p) {
    for (int k = 0; k < run.model.dim(); ++k) {
      const PeriodicStatistics s = periodic_statistics(run.output.times(), run.output.history(p, k),
                                                       run.config.statistics_periods);
      const std::string key = run.output.points()[p].name + "_" + kAxes[k];
      if (!s.valid) {
        fsi::common::log::warning("no periodic statistics for ", key, ": ", s.reason);
        all_valid = false;
        continue;
      }
      run.set_result(key + "_mean", s.mean);
      run.set_result(key + "_amplitude", s.amplitude);
      run.set_result(key + "_frequency", s.frequency);
      run.summary.set(key + "_periods_found", s.periods_found);
      fsi::common::log::info(key, ": mean ", s.mean, ", amplitude ", s.amplitude, ", frequency ",
                             s.frequency, " Hz over [", s.window_start, ", ", s.window_end, "] s");
    }
  }
  run.summary.set("statistics_valid", all_valid);
}

void run_dynamic(Run& run) {
  const SolidTimeSettings& time = run.config.time;
  FSI_CHECK(time.dt.has_value(), run.config.source << ": time.dt is required for a dynamic run");
  const double dt = *time.dt;
  std::int64_t steps = static_cast<std::int64_t>(std::ceil(time.end_time / dt - 1e-9));
  if (time.max_steps > 0) {
    steps = std::min(steps, time.max_steps);
  }
  run.summary.set("dt", dt);
  NewmarkIntegrator integrator(run.model, run.config.newmark, run.config.newton,
                               run.config.linear_solver);
  const std::vector<double> zero(run.model.num_dofs(), 0.0);
  integrator.initialize(zero, zero);
  integrator.set_timers(&run.timers);
  const auto nodes = static_cast<std::int64_t>(run.model.num_nodes());
  const int dim = run.model.dim();
  fsi::common::RunGuard guard(run.comm, run.config.checkpoint, run.run_dir.path(),
                              {.program = "solid", .config_hash = run.config_hash});
  if (run.restart) {
    read_solid_restart(run.comm, *run.restart, run.config_hash,
                       [&](const fsi::common::CheckpointReader& r) {
                         restore_newmark_state(r, run.comm, integrator, nodes, dim);
                       });
  }
  auto write_row = [&](int iterations) {
    const double kinetic = integrator.kinetic_energy();
    const double strain = integrator.strain_energy();
    const double potential = -run.model.dead_load_work(integrator.displacement());
    run.output.write_qoi(integrator.time(), integrator.displacement(),
                         std::vector<double>{kinetic, strain, kinetic + strain + potential,
                                             static_cast<double>(iterations)});
  };
  write_row(0);
  run.output.write_fields(0.0, integrator.displacement(), integrator.velocity());
  FSI_CHECK(integrator.steps() < steps,
            "--restart: the checkpoint is at step "
                << integrator.steps() << ", t = " << integrator.time()
                << " s, the end of this run (" << steps
                << " steps): raise time.end_time (or time.max_steps) to run on");
  fsi::common::Progress progress(run.comm, {.label = "solid",
                                            .t_start = integrator.time(),
                                            .t_end = dt * steps,
                                            .step_start = integrator.steps()});
  for (std::int64_t n = integrator.steps() + 1; n <= steps; ++n) {
    const double h = std::min(dt, time.end_time - integrator.time());
    {
      ScopedTimer t(run.timers, "time steps");
      record_newton(run, integrator.step(h > 1e-12 * dt ? h : dt));
    }
    const auto d = integrator.displacement();
    std::copy(d.begin(), d.end(), run.d.begin());
    const bool last = n == steps;
    if (n % run.config.output.qoi_every == 0 || last) {
      write_row(run.newton_last);
    }
    if ((run.config.output.every > 0 && n % run.config.output.every == 0) || last) {
      ScopedTimer t(run.timers, "output");
      run.output.write_fields(integrator.time(), d, integrator.velocity());
    }
    progress.update(n, integrator.time());
    const fsi::common::RunGuard::Decision decision = guard.after_step(n);
    if (decision.checkpoint) {
      ScopedTimer t(run.timers, "checkpoint");
      fsi::common::CheckpointWriter w = guard.begin_checkpoint(n, integrator.time());
      write_newmark_state(w, run.comm, integrator, nodes, dim);
      guard.commit_checkpoint(w);
    }
    if (decision.stop)
      guard.stop(decision.stop, n, integrator.time());  // throws RunStopped
  }
  progress.finish(steps, integrator.time());
  dynamic_statistics(run);
}

/// The ranks computed the same thing; check that they agree bit for bit.
void check_replicas_agree(MPI_Comm comm, std::span<const double> d) {
  double sum = 0.0;
  for (const double x : d) {
    sum += x;
  }
  double lo = sum, hi = sum;
  MPI_Allreduce(MPI_IN_PLACE, &lo, 1, MPI_DOUBLE, MPI_MIN, comm);
  MPI_Allreduce(MPI_IN_PLACE, &hi, 1, MPI_DOUBLE, MPI_MAX, comm);
  FSI_ASSERT(lo == hi || (std::isnan(lo) && std::isnan(hi)),
             "the replicated solid ranks diverged (checksums " << lo << " and " << hi << ")");
}

void set_references(Run& run) {
  for (const ReferenceValue& r : run.config.references) {
    const auto it = run.results.find(r.key);
    if (it == run.results.end()) {
      fsi::common::log::warning("reference key '", r.key, "' is not a result of this run");
      continue;
    }
    run.summary.set(r.key + "_reference", r.value);
    run.summary.set(r.key + "_error", (it->second - r.value) / std::abs(r.value));
  }
}

/// Mesh the .geo (quadratic cells, size h) into the run directory, or read the .msh.
/// @note Collective over comm.
fsi::common::Mesh load_solid_mesh(const SolidConfig& config,
                                  const fsi::common::RunDirectory& run_dir, MPI_Comm comm,
                                  fsi::common::Timers& timers) {
  ScopedTimer t(timers, "mesh");
  return fsi::common::load_mesh(
      fsi::common::config_mesh_spec(config.mesh.file, config.mesh.size, config.mesh.parameters,
                                    /*order=*/2, run_dir.path()),
      comm);
}

/// The run's bookkeeping keys, then summary.yaml (rank 0). @note Collective over run.comm.
void write_summary(Run& run, const fsi::common::RunDirectory& run_dir,
                   const std::filesystem::path& config_file) {
  fsi::common::SummaryWriter& summary = run.summary;
  summary.set("wall_time_s", run.timers.wall_s());
  summary.set("steps", static_cast<std::int64_t>(run.steps));
  if (run.config.analysis == AnalysisKind::static_equilibrium) {
    summary.set("dt", 0.0);  // statics has load steps, not time steps
  }
  summary.set("nodes", static_cast<std::int64_t>(run.model.num_nodes()));
  summary.set("elements", static_cast<std::int64_t>(run.model.num_cells()));
  summary.set("unknowns", static_cast<std::int64_t>(run.model.num_dofs()));
  summary.set("newton_iterations_total", static_cast<std::int64_t>(run.newton_total));
  summary.set("newton_iterations_per_step",
              run.steps > 0 ? static_cast<double>(run.newton_total) / run.steps : 0.0);
  summary.set("newton_iterations_max", run.newton_max);
  for (const auto& row : run.timers.rows(run.comm)) {
    if (row.path == "time steps" || row.path == "load steps") {
      summary.set("time_per_step_s", run.steps > 0 ? row.total_s / run.steps : 0.0);
    }
  }
  summary.set("config_file", config_file.string());
  summary.write(run.comm, run_dir.path() / "summary.yaml");
}

}  // namespace

fsi::common::config::Schema solid_config_schema() {
  return {"solid",
          "solid.yaml: the hyperelastic solid (Oks et al. 2022, §2.2), standalone or coupled",
          [](fsi::common::config::Block& root) {
            (void)read_solid_config(root, "solid.yaml");
            (void)read_coupled_solid_settings(root);  // the coupled driver's block
          }};
}

int run_solid(const fsi::common::cli::Options& cli, const std::vector<std::string>& command_line,
              MPI_Comm comm) {
  fsi::common::Timers timers;
  const auto doc = fsi::common::config::Document::from_file(cli.config_file, cli.overrides);
  fsi::common::config::Block root = doc.root("solid");
  const SolidConfig config = read_solid_config(root, cli.config_file);
  root.finish();
  fsi::common::log::info("resolved config:\n", doc.resolved_yaml());

  const auto dir = cli.output_dir.value_or(fsi::common::default_output_directory(cli.config_file));
  const fsi::common::RunDirectory run_dir =
      fsi::common::RunDirectory::create(comm, dir,
                                        {.program = "solid",
                                         .force = cli.force,
                                         .config_file = cli.config_file,
                                         .command_line = command_line});
  if (fsi::common::comm_rank(comm) == 0) {
    run_dir.write_file("config.resolved.yaml", doc.resolved_yaml());
  }

  const fsi::common::Mesh mesh = load_solid_mesh(config, run_dir, comm, timers);
  const bool dynamic = config.analysis == AnalysisKind::dynamic;
  FSI_CHECK(dynamic || !cli.restart_dir,
            cli.config_file.string()
                << ": --restart needs a dynamic analysis (a static one writes no checkpoints; "
                   "its load steps take seconds)");
  std::unique_ptr<SolidModel> model;
  std::vector<PointProbe> probes;
  {
    ScopedTimer t(timers, "setup");
    model = std::make_unique<SolidModel>(mesh, Material(config.law, config.lame), config.density,
                                         config.conditions, /*allow_floating=*/dynamic);
    for (const PointSettings& p : config.points) {
      probes.push_back(locate_point(model->mesh(), p.name, p.x, p.where));
    }
  }
  fsi::common::log::info("solid: ", model->num_nodes(), " nodes, ", model->num_cells(), " ",
                         fsi::common::cell_type_name(mesh.cell_type), " cells, ", model->num_dofs(),
                         " unknowns; ", material_law_name(config.law), ", mu = ", config.lame.mu,
                         " Pa, lambda = ", config.lame.lambda, " Pa");

  const std::vector<std::string> extra =
      dynamic ? std::vector<std::string>{"kinetic_energy", "strain_energy", "total_energy",
                                         "newton_iterations"}
              : std::vector<std::string>{"strain_energy", "newton_iterations"};
  detail::SolidOutput output(comm, run_dir, *model, std::move(probes),
                             dynamic ? "time" : "load_factor", extra, dynamic);
  fsi::common::SummaryWriter summary;
  summary.set("status", "running");
  summary.set("analysis", dynamic ? "dynamic" : "static");
  Run run{comm,
          config,
          *model,
          output,
          timers,
          summary,
          std::vector<double>(model->num_dofs()),
          0,
          0,
          0,
          0,
          {},
          run_dir,
          cli.restart_dir,
          fsi::common::config_fingerprint(doc.resolved_yaml())};
  try {
    if (dynamic) {
      run_dynamic(run);
    } else {
      run_static(run);
    }
  } catch (const fsi::common::Error& e) {
    // A stop by SIGINT/SIGTERM is no failure: its checkpoint resumes the run.
    const bool stopped = dynamic_cast<const fsi::common::RunStopped*>(&e) != nullptr;
    const char* status = stopped ? "stopped" : "failed";
    fsi::common::log::info("stopped after ", run.steps, " completed steps; ",
                           run_dir.path().string(), " keeps their output (summary.yaml: status \"",
                           status, "\")");
    summary.set("status", status);
    summary.set("failure", e.what());
    write_summary(run, run_dir, cli.config_file);
    throw;
  }
  check_replicas_agree(comm, run.d);
  summary.set("status", "completed");
  set_references(run);
  write_summary(run, run_dir, cli.config_file);
  fsi::common::log::info("timings:\n", timers.table(comm));
  fsi::common::log::info("summary:\n", summary.text());
  return 0;
}

}  // namespace fsi::solid
