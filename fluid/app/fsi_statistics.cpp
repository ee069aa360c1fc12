// fsi-statistics RUN_DIR [--set coupling.KEY=VALUE]...
// Re-analyse a coupled run: the periodic statistics of its qoi.csv (tip displacement,
// drag, lift; coupled_run_statistics.hpp) under the settings of its fluid.config.resolved.yaml,
// changed by --set (e.g. coupling.force_harmonics=0 for the raw forces, or
// coupling.periodic_tolerance=0.05). Prints the table and writes RUN_DIR/statistics.yaml; the
// run's summary.yaml is left as the run wrote it. A run still going, or stopped, has no qoi.csv
// yet: its fluid-qoi.csv and solid-qoi.csv are joined as the run's end would. One process, no mesh:
// seconds on a long run.
#include <mpi.h>

#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "fsi/common/config_document.hpp"
#include "fsi/common/error.hpp"
#include "fsi/common/stderr_line.hpp"
#include "fsi/common/summary_writer.hpp"
#include "fsi/fluid/coupled_fluid_settings.hpp"
#include "fsi/fluid/coupled_qoi_table.hpp"
#include "fsi/fluid/coupled_run_statistics.hpp"

namespace {

constexpr const char* kUsage =
    "usage: fsi-statistics RUN_DIR [--set coupling.KEY=VALUE]...\n"
    "  the periodic statistics of a coupled run directory's qoi.csv, with the coupling settings\n"
    "  of its fluid.config.resolved.yaml changed by --set (e.g. --set\n"
    "  coupling.force_harmonics=0); prints them and writes RUN_DIR/statistics.yaml\n";

int run(const std::vector<std::string>& args) {
  if (args.empty() || args[0] == "-h" || args[0] == "--help") {
    std::cout << kUsage;
    return args.empty() ? 2 : 0;
  }
  const std::filesystem::path dir = args[0];
  std::vector<std::string> overrides;
  for (std::size_t i = 1; i < args.size(); ++i) {
    FSI_CHECK(args[i] == "--set" && i + 1 < args.size(), "unexpected argument '" << args[i] << "'\n"
                                                                                 << kUsage);
    FSI_CHECK(args[i + 1].rfind("coupling.", 0) == 0,
              "--set " << args[i + 1] << ": only coupling.* keys change the statistics");
    overrides.push_back(args[++i]);
  }
  const auto config = dir / "fluid.config.resolved.yaml";
  FSI_CHECK(std::filesystem::exists(config),
            config.string() << " not found: RUN_DIR must be the run directory of a coupled run");
  const auto doc = fsi::common::config::Document::from_file(config, overrides);
  const auto settings = fsi::fluid::read_coupled_fluid_settings(doc.root("fluid"));
  FSI_CHECK(settings.has_value(), config.string() << " has no 'coupling' block: not a coupled run");
  // qoi.csv once the run has ended; the two programs' series of a run still going or stopped.
  const fsi::fluid::QoiTable series = std::filesystem::exists(dir / "qoi.csv")
                                          ? fsi::fluid::read_qoi_table(dir / "qoi.csv")
                                          : fsi::fluid::join_coupled_series(dir);
  fsi::common::SummaryWriter summary;
  const auto statistics = fsi::fluid::summarise_run_statistics(series, *settings, summary);
  summary.set("periodic", statistics.all_periodic);
  summary.write(MPI_COMM_SELF, dir / "statistics.yaml");
  std::cout << "  quantity              this run    reference     error\n"
            << statistics.table << "  written: " << (dir / "statistics.yaml").string() << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);  // the summary writer writes through MPI-IO helpers (one rank)
  int code = 0;
  try {
    code = run(std::vector<std::string>(argv + 1, argv + argc));
  } catch (const fsi::common::Error& e) {
    fsi::common::write_stderr_line("fsi-statistics", std::string("error: ") + e.what());
    code = 1;
  }
  MPI_Finalize();
  return code;
}
