// Joining the fluid's and the solid's series, periodic statistics, summary.yaml and the table of
// results beside the reference (coupled_summary.hpp).
#include "fsi/postprocess/coupled_summary.hpp"

#include <sstream>

#include "fsi/common/error.hpp"
#include "fsi/common/log.hpp"
#include "fsi/common/mpi_utils.hpp"
#include "fsi/common/qoi_writer.hpp"
#include "fsi/common/summary_writer.hpp"
#include "fsi/postprocess/coupled_series.hpp"
#include "fsi/postprocess/qoi_table.hpp"
#include "fsi/postprocess/run_statistics.hpp"
#include "fsi/postprocess/solid_summary.hpp"

namespace fsi::postprocess {
namespace {

void write_joined(const std::filesystem::path& file, const QoiTable& s) {
  common::QoiWriter writer(MPI_COMM_SELF, file, s.names);
  std::vector<double> row(s.names.size());
  for (std::size_t i = 0; i < s.columns.front().size(); ++i) {
    for (std::size_t j = 0; j < row.size(); ++j) row[j] = s.columns[j][i];
    writer.write_row(row);
  }
}

void write_summary_on_rank0(const CoupledRunFacts& f) {
  const StatisticsSettings& settings = *f.settings;
  const QoiTable series = join_coupled_series(f.run_dir);
  write_joined(f.run_dir / "qoi.csv", series);

  common::SummaryWriter summary;
  summary.set("scene", f.scene);
  std::ostringstream table;
  table << "  quantity              this run    reference     error\n";
  const RunStatistics statistics = summarise_run_statistics(series, settings, summary);
  const bool all_periodic = statistics.all_periodic;
  table << statistics.table;
  summary.set("periodic", all_periodic);
  summary.set("wall_time_s", f.wall_time_s);
  summary.set("steps", f.steps);
  summary.set("dt", f.dt);
  summary.set("end_time", f.time);
  summary.set("nodes", f.nodes);
  summary.set("cells", f.cells);
  summary.set("ranks", f.ranks);
  for (const auto& [key, seconds] : f.timings) summary.set(key, seconds);
  merge_solid_summary(f.run_dir / kSolidSummaryFile, summary);
  summary.set("command", f.command_line);
  summary.write(MPI_COMM_SELF, f.run_dir / "summary.yaml");

  common::log::info("time step: ", f.dt_explanation);
  common::log::info(
      "results over the last periods (", f.scene, ", ", f.steps, " steps of ", f.dt, " s, wall ",
      f.wall_time_s, " s):\n", table.str(),
      all_periodic ? "" : "  (not all signals periodic yet: see the warnings above)\n",
      "  written: ", (f.run_dir / "summary.yaml").string(), ", ", (f.run_dir / "qoi.csv").string());
}

}  // namespace

void write_coupled_summary(MPI_Comm comm, const CoupledRunFacts& facts) {
  FSI_ASSERT(facts.settings != nullptr, "no settings");
  bool ok = true;
  std::string message;
  if (common::comm_rank(comm) == 0) {
    try {
      write_summary_on_rank0(facts);
    } catch (const common::Error& e) {
      ok = false;
      message = e.what();
    }
  }
  common::collective_check(comm, ok, message);
}

}  // namespace fsi::postprocess
