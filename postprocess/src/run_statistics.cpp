// Periodic statistics of a coupled run's series (run_statistics.hpp).
#include "fsi/postprocess/run_statistics.hpp"

#include <cmath>
#include <cstdio>
#include <optional>
#include <sstream>
#include <utility>
#include <vector>

#include "fsi/common/error.hpp"
#include "fsi/common/log.hpp"
#include "fsi/postprocess/periodic_statistics.hpp"

namespace fsi::postprocess {
namespace {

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
                      const StatisticsSettings& settings, common::SummaryWriter& summary,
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
/// frequency over the tip's window (periodic_statistics.hpp says why) when `tip_y` is given; by
/// the displacement's rules on the raw signal when it is null.
PeriodicSignalStatistics force_statistics(const std::string& signal, const std::vector<double>& t,
                                          const std::vector<double>& y,
                                          const PeriodicSignalStatistics* tip_y,
                                          const StatisticsSettings& settings,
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

RunStatistics summarise_run_statistics(const QoiTable& series, const StatisticsSettings& settings,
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

}  // namespace fsi::postprocess
