// A stand-in program that runs the config layer the way fluid and solid are meant to: parse the
// command line, read and validate the config, create the run directory, store the resolved config,
// time a few "steps" with a progress report, print the timer table. Only main() catches errors.
//
// It registers itself for docs/config.md (tests/config/CMakeLists.txt) until a real program does.
#include <mpi.h>

#include <iostream>

#include "example_reader.hpp"
#include "fsi/common/cli.hpp"
#include "fsi/common/config.hpp"
#include "fsi/common/error.hpp"
#include "fsi/common/log.hpp"
#include "fsi/common/progress.hpp"
#include "fsi/common/run_directory.hpp"
#include "fsi/common/timer.hpp"

namespace {

namespace config = fsi::common::config;
namespace log = fsi::common::log;

constexpr const char* kProgram = "config_reference_example";
constexpr const char* kDescription =
    "Reads a small solver-shaped config (the example reader of the config tests), writes "
    "config.resolved.yaml into the output directory and times a few empty steps. It stands in "
    "for the real programs in the config reference until they register themselves.";

const config::Schema& schema() {
  static const config::Schema s{kProgram, kDescription,
                                [](config::Block& root) { (void)fsi::test::read_example(root); }};
  return s;
}

int run(int argc, char** argv, MPI_Comm comm) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  const fsi::common::cli::Options cli = fsi::common::cli::parse(argc, argv);
  if (cli.help || cli.print_config_reference) {
    if (rank == 0) {
      std::cout << (cli.help ? fsi::common::cli::help_text(kProgram, kDescription)
                             : config::reference_markdown({schema()}));
    }
    return 0;
  }
  log::configure(kProgram, comm, cli.log_level);
  log::set_all_ranks(cli.log_all_ranks);

  fsi::common::Timers timers;
  const config::Document document = config::Document::from_file(cli.config_file, cli.overrides);
  const fsi::test::ExampleConfig cfg = config::read(document, kProgram, fsi::test::read_example);
  log::info("config ", cli.config_file.string(), " resolved:\n", document.resolved_yaml());

  const auto dir = cli.output_dir.value_or(fsi::common::default_output_directory(cli.config_file));
  const fsi::common::RunDirectory run_dir = fsi::common::RunDirectory::create(
      comm, dir,
      {kProgram, cli.force, cli.config_file, std::vector<std::string>(argv, argv + argc)});
  run_dir.write_file_on_root(comm, "config.resolved.yaml", document.resolved_yaml());

  fsi::common::Progress progress(comm, {.label = kProgram, .t_start = 0.0, .t_end = cfg.t_end});
  std::int64_t step = 0;
  double t = 0.0;
  for (; t < cfg.t_end - 0.5 * cfg.dt && step < 1000; ++step) {
    fsi::common::ScopedTimer timer(timers, "step");
    t += cfg.dt;
    progress.update(step + 1, t);
  }
  progress.finish(step, t);
  const std::string table = timers.table(comm);  // collective: every rank calls it
  log::info("timings:\n", table);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  int status = 0;
  try {
    status = run(argc, argv, MPI_COMM_WORLD);
  } catch (const fsi::common::Error& e) {
    // User errors are raised on every rank alike (checked before collectives, or broadcast from
    // the rank that found them): rank 0 reports.
    if (rank == 0)
      std::cerr << "[" << kProgram << "] error: " << e.what() << std::endl;
    status = 1;
  } catch (const std::exception& e) {
    // A bug may be rank-local: report it where it happened and take the whole job down.
    std::cerr << "[" << kProgram << "] internal error on rank " << rank << ": " << e.what()
              << std::endl;
    MPI_Abort(MPI_COMM_WORLD, 2);
  }
  MPI_Finalize();
  return status;
}
