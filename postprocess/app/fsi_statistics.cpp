// fsi-statistics RUN_DIR... [--set coupling.KEY=VALUE]...
// Re-analyse a coupled run: the periodic statistics of its series (tip displacement, drag, lift;
// run_statistics.hpp) under the coupling settings of its fluid.config.resolved.yaml,
// changed by --set (e.g. coupling.force_harmonics=0 for the raw forces, or
// coupling.periodic_tolerance=0.05). Prints the table and writes statistics.yaml into the last
// RUN_DIR, with the settings it used; the runs' summary.yaml files are left as they were.
//
// A run still going, or stopped, has no qoi.csv yet: its fluid-qoi.csv and solid-qoi.csv are
// joined as the run's end would. Several RUN_DIRs are the parts of one run resumed from
// checkpoints (docs/operations.md), in time order: each part's rows before the next part's first
// time are kept, so the periods that span a restart count. One process, no mesh: seconds.
#include <mpi.h>

#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "fsi/common/config_document.hpp"
#include "fsi/common/error.hpp"
#include "fsi/common/stderr_line.hpp"
#include "fsi/common/summary_writer.hpp"
#include "fsi/postprocess/coupled_series.hpp"
#include "fsi/postprocess/qoi_table.hpp"
#include "fsi/postprocess/run_statistics.hpp"
#include "fsi/postprocess/statistics_settings.hpp"

namespace {

namespace fs = std::filesystem;
using fsi::postprocess::QoiTable;

constexpr const char* kUsage =
    "usage: fsi-statistics RUN_DIR... [--set coupling.KEY=VALUE]...\n"
    "  the periodic statistics of a coupled run directory's series, with the coupling settings\n"
    "  of its fluid.config.resolved.yaml changed by --set (e.g. --set\n"
    "  coupling.force_harmonics=0); several RUN_DIRs: the parts of one resumed run, in time\n"
    "  order. Prints them and writes statistics.yaml into the last RUN_DIR.\n";

/// One part's series: qoi.csv once the run has ended, else the two programs' series joined.
QoiTable part_series(const fs::path& dir) {
  return fs::exists(dir / "qoi.csv") ? fsi::postprocess::read_qoi_table(dir / "qoi.csv")
                                     : fsi::postprocess::join_coupled_series(dir);
}

/// `earlier` followed by `later`: earlier's rows before later's first time, then all of later's.
QoiTable append_part(const QoiTable& earlier, const QoiTable& later) {
  FSI_CHECK(earlier.names == later.names, later.file.string()
                                              << ": its columns differ from those of "
                                              << earlier.file.string() << " (not one run)");
  if (later.rows() == 0)
    return earlier;
  const double start = later.column("time").front();
  const std::vector<double>& t = earlier.column("time");
  std::size_t keep = 0;
  while (keep < t.size() && t[keep] < start) ++keep;
  QoiTable out = later;
  for (std::size_t j = 0; j < out.columns.size(); ++j) {
    std::vector<double> column(earlier.columns[j].begin(), earlier.columns[j].begin() + keep);
    column.insert(column.end(), later.columns[j].begin(), later.columns[j].end());
    out.columns[j] = std::move(column);
  }
  return out;
}

/// The statistics keys of a run's resolved fluid config, changed by the --set overrides.
fsi::postprocess::StatisticsSettings read_settings(const fs::path& config_file,
                                                   const std::vector<std::string>& overrides) {
  namespace config = fsi::common::config;
  const auto doc = config::Document::from_file(config_file, overrides);
  const config::Block root = doc.root("fluid");
  FSI_CHECK(root.contains("coupling"),
            config_file.string() << " has no top-level 'coupling' block: not a coupled run");
  // Only the statistics keys of the coupling block are read here; the others are the fluid's.
  const auto settings =
      fsi::postprocess::read_statistics_settings(root.block("coupling").required());
  // The overrides alone, where every key must be a statistics key: a mistyped --set key is refused
  // with a "did you mean" (finish() on the whole coupling block would refuse the fluid's keys).
  const auto overridden =
      config::Document::from_string("coupling: {}\n", config_file.string(), overrides);
  const config::Block overridden_root = overridden.root("fluid");
  (void)fsi::postprocess::read_statistics_settings(overridden_root.block("coupling").required());
  overridden_root.finish();
  return settings;
}

int run(const std::vector<std::string>& args) {
  if (!args.empty() && (args[0] == "-h" || args[0] == "--help")) {
    std::cout << kUsage;
    return 0;
  }
  std::vector<fs::path> parts;
  std::vector<std::string> overrides;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] != "--set") {
      FSI_CHECK(args[i].rfind("--", 0) != 0, "unexpected option '" << args[i] << "'\n" << kUsage);
      parts.emplace_back(args[i]);
      continue;
    }
    FSI_CHECK(i + 1 < args.size(), "--set needs coupling.KEY=VALUE\n" << kUsage);
    FSI_CHECK(args[i + 1].rfind("coupling.", 0) == 0,
              "--set " << args[i + 1] << ": only coupling.* keys change the statistics");
    overrides.push_back(args[++i]);
  }
  FSI_CHECK(!parts.empty(), "no run directory given\n" << kUsage);
  const fs::path dir = parts.back();
  const fs::path config_file = dir / "fluid.config.resolved.yaml";
  FSI_CHECK(fs::exists(config_file), config_file.string()
                                         << " not found: RUN_DIR must be the run directory of a "
                                            "coupled run");
  const fsi::postprocess::StatisticsSettings settings = read_settings(config_file, overrides);

  QoiTable series = part_series(parts.front());
  for (std::size_t p = 1; p < parts.size(); ++p)
    series = append_part(series, part_series(parts[p]));

  fsi::common::SummaryWriter summary;
  // What these statistics were taken with, so that a table built from the file can say so.
  summary.set("force_harmonics", settings.force_harmonics);
  summary.set("periodic_tolerance", settings.periodic_tolerance);
  std::string sets;
  for (const auto& o : overrides) sets += (sets.empty() ? "" : " ") + o;
  summary.set("overrides", sets);
  summary.set("parts", static_cast<int>(parts.size()));
  const auto statistics = fsi::postprocess::summarise_run_statistics(series, settings, summary);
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
  } catch (const std::exception& e) {
    fsi::common::write_stderr_line("fsi-statistics", std::string("internal error: ") + e.what());
    code = 3;
  }
  MPI_Finalize();
  return code;
}
