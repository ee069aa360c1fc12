// Periodic statistics of a coupled run's series (coupled_run_statistics.hpp).
#include "fsi/fluid/coupled_run_statistics.hpp"

#include <cmath>
#include <cstdio>
#include <optional>
#include <sstream>
#include <utility>
#include <vector>

#include "fsi/common/error.hpp"
#include "fsi/common/log.hpp"
#include "fsi/fluid/coupled_statistics.hpp"

namespace fsi::fluid {
namespace {

/// Append a column to a table being built.
void add_column(QoiTable& table, std::string name, std::vector<double> values) {
  table.names.push_back(std::move(name));
  table.columns.push_back(std::move(values));
}

/// Display unit of a summary key: mm for displacements, N for forces, Hz for frequencies.
std::pair<double, const char*> display_unit(const std::string& key) {
  if (key.find("frequency") != std::string::npos)
    return {1.0, "Hz"};
  if (key.rfind("tip_", 0) == 0)
    return {1e3, "mm"};
  return {1.0, "N"};
}

/// Statistics of one signal into the summary, and its table rows.
void summarise_signal(const std::string& signal, const PeriodicSignalStatistics& st,
                      const CoupledFluidSettings& settings, common::SummaryWriter& summary,
                      std::ostringstream& table, bool& all_periodic) {
  summary.set(signal + "_periodic", st.periodic);
  all_periodic = all_periodic && st.periodic;
  if (!st.valid) {
    common::log::warning(signal, ": no statistics: ", st.reason);
    table << "  " << signal << ": no statistics (" << st.reason << ")\n";
    return;
  }
  if (!st.periodic)
    common::log::warning(signal, ": not periodic yet: ", st.reason);
  summary.set(signal + "_window_start", st.window_start);
  summary.set(signal + "_window_end", st.window_end);
  const std::pair<const char*, double> values[] = {
      {"mean", st.mean}, {"amplitude", st.amplitude}, {"frequency", st.frequency}};
  for (const auto& [what, value] : values) {
    const std::string key = signal + "_" + what;
    summary.set(key, value);
    const auto [scale, unit] = display_unit(key);
    char line[200];
    const auto ref = settings.reference.find(key);
    if (ref != settings.reference.end()) {
      const double error = (value - ref->second) / std::abs(ref->second);
      summary.set(key + "_error", error);
      std::snprintf(line, sizeof line, "  %-18s %12.5g %12.5g %-3s %+8.2f %%\n", key.c_str(),
                    scale * value, scale * ref->second, unit, 100.0 * error);
    } else {
      std::snprintf(line, sizeof line, "  %-18s %12.5g %12s %-3s\n", key.c_str(), scale * value,
                    "-", unit);
    }
    table << line;
  }
}

/// The statistics of drag or lift: from their first force_harmonics harmonics of the tip's y
/// frequency over the tip's window (coupled_statistics.hpp says why) when `tip_y` is given; by
/// the displacement's rules on the raw signal when it is null.
PeriodicSignalStatistics force_statistics(const std::string& signal, const std::vector<double>& t,
                                          const std::vector<double>& y,
                                          const PeriodicSignalStatistics* tip_y,
                                          const CoupledFluidSettings& settings,
                                          common::SummaryWriter& summary) {
  if (tip_y == nullptr) {
    PeriodicSettings raw;
    raw.tolerance = settings.periodic_tolerance;
    return periodic_signal_statistics(t, y, raw);
  }
  HarmonicSettings hs;
  hs.harmonics = settings.force_harmonics;
  hs.tolerance = settings.periodic_tolerance;
  const PeriodicSignalStatistics st = harmonic_signal_statistics(t, y, tip_y->crossings, hs);
  if (st.valid) {
    summary.set(signal + "_harmonics", settings.force_harmonics);
    summary.set(signal + "_raw_mean", st.raw_mean);
    summary.set(signal + "_raw_amplitude", st.raw_amplitude);
    summary.set(signal + "_residual_rms", st.residual_rms);
  }
  return st;
}

}  // namespace

QoiTable join_coupled_series(const std::filesystem::path& dir) {
  const QoiTable fluid = read_qoi_table(dir / kFluidSeriesFile);
  QoiTable out;
  out.file = dir / kFluidSeriesFile;  // errors about the joined table name the fluid's series
  std::vector<double> t = fluid.column("time");
  std::vector<double> drag = fluid.column("body_drag"), lift = fluid.column("body_lift");
  std::vector<double> body_drag = drag, body_lift = lift;
  const auto solid_file = dir / kSolidSeriesFile;
  if (!std::filesystem::exists(solid_file)) {
    common::log::warning(
        "no ", solid_file.string(),
        ": the solid wrote its series elsewhere (give both programs the same --output);"
        " drag and lift below are the rigid part's only, no tip displacement");
    add_column(out, "time", t);
    add_column(out, "drag", drag);
    add_column(out, "lift", lift);
  } else {
    const QoiTable solid = read_qoi_table(solid_file);
    // The solid records its last step too, so an ended run's series spans the fluid's; a run
    // still going or stopped holds at least its first row (a resumed one, its first record).
    FSI_CHECK(solid.rows() >= 1, solid_file.string() << ": no rows (expected the solid's series)");
    const std::vector<double>& ts = solid.column("time");
    // A run still going may have written the fluid's row of a step before the solid's: keep the
    // fluid's times the solid's series covers, instead of holding the solid's last value.
    std::size_t rows = 0;
    while (rows < t.size() && t[rows] <= ts.back() + 1e-12 * std::abs(ts.back())) ++rows;
    for (auto* column : {&t, &drag, &lift, &body_drag, &body_lift}) column->resize(rows);
    add_column(out, "time", t);
    // The tip columns exist only when the solid names a point (solid.yaml `points:`); a scene
    // without one still gets its forces.
    if (solid.has("tip_x") && solid.has("tip_y")) {
      add_column(out, "tip_x", resample(ts, solid.column("tip_x"), t));
      add_column(out, "tip_y", resample(ts, solid.column("tip_y"), t));
    }
    const auto flag_drag = resample(ts, solid.column("flag_drag"), t);
    const auto flag_lift = resample(ts, solid.column("flag_lift"), t);
    for (std::size_t i = 0; i < t.size(); ++i) {
      drag[i] += flag_drag[i];
      lift[i] += flag_lift[i];
    }
    add_column(out, "drag", drag);
    add_column(out, "lift", lift);
    add_column(out, "flag_drag", flag_drag);
    add_column(out, "flag_lift", flag_lift);
  }
  add_column(out, "body_drag", body_drag);
  add_column(out, "body_lift", body_lift);
  return out;
}

RunStatistics summarise_run_statistics(const QoiTable& series, const CoupledFluidSettings& settings,
                                       common::SummaryWriter& summary) {
  RunStatistics out;
  std::ostringstream table;
  const std::vector<double>& t = series.column("time");
  PeriodicSettings ps;
  ps.tolerance = settings.periodic_tolerance;
  std::optional<PeriodicSignalStatistics> tip_y;
  for (const char* signal : {"tip_x", "tip_y"}) {
    if (series.has(signal)) {
      const PeriodicSignalStatistics st = periodic_signal_statistics(t, series.column(signal), ps);
      summarise_signal(signal, st, settings, summary, table, out.all_periodic);
      if (std::string(signal) == "tip_y")
        tip_y = st;
    }
  }
  // Forces from their harmonics when asked for and the tip has periods to take them over.
  const PeriodicSignalStatistics* base =
      settings.force_harmonics > 0 && tip_y && tip_y->valid ? &*tip_y : nullptr;
  for (const char* signal : {"drag", "lift"}) {
    if (series.has(signal)) {
      const PeriodicSignalStatistics st =
          force_statistics(signal, t, series.column(signal), base, settings, summary);
      summarise_signal(signal, st, settings, summary, table, out.all_periodic);
      if (base && st.valid) {
        char line[200];
        std::snprintf(line, sizeof line,
                      "    (%s from its first %d harmonics of tip_y's frequency; raw samples %.5g "
                      "+- %.5g N, removed rms %.3g N)\n",
                      signal, settings.force_harmonics, st.raw_mean, st.raw_amplitude,
                      st.residual_rms);
        table << line;
      }
    }
  }
  out.table = table.str();
  return out;
}

}  // namespace fsi::fluid
