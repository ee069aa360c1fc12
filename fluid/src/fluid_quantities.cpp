// Quantities of interest of a fluid run and their end-of-run analysis.
#include "fsi/fluid/fluid_quantities.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "fsi/common/error.hpp"

namespace fsi::fluid {
namespace {

bool is_bookkeeping(const std::string& column) {
  return column == "time" || column == "dt" || column == "pressure_iterations";
}

}  // namespace

FluidQuantities::FluidQuantities(FluidSolver& solver, const QuantitySettings& settings)
    : settings_(settings) {
  const int d = solver.dim();
  std::vector<ForceSettings> forces = settings.forces;
  for (auto& f : forces) {
    if (f.drag_direction.empty()) {
      f.drag_direction.assign(static_cast<std::size_t>(d), 0.0);
      f.drag_direction[0] = 1.0;
    }
    if (f.lift_direction.empty()) {
      f.lift_direction.assign(static_cast<std::size_t>(d), 0.0);
      f.lift_direction[1] = 1.0;
    }
    FSI_CHECK(
        f.drag_direction.size() == static_cast<std::size_t>(d) &&
            f.lift_direction.size() == static_cast<std::size_t>(d),
        "quantities.forces '" << f.name << "': drag/lift directions need " << d << " components");
  }
  columns_ = {"time", "dt"};
  if (!forces.empty()) {
    forces_ = std::make_unique<ReactionForces>(solver.mesh(), solver.boundary_state(), forces,
                                               solver.config().fluid.density);
    solver.request_reaction(forces_->mask());
    for (const auto& f : forces) {
      const std::string prefix = forces.size() > 1 ? f.name + "_" : "";
      columns_.push_back(prefix + "drag");
      columns_.push_back(prefix + "lift");
      if (f.reference_velocity) {
        columns_.push_back(prefix + "drag_coefficient");
        columns_.push_back(prefix + "lift_coefficient");
      }
    }
  }
  if (!settings.probes.empty()) {
    probes_ = std::make_unique<PointProbes>(solver.mesh(), settings.probes);
    for (const auto& p : settings.probes) columns_.push_back("p_" + p.name);
    if (settings.pressure_difference) {
      dp_first_ = probes_->index(settings.pressure_difference->first);
      dp_second_ = probes_->index(settings.pressure_difference->second);
      columns_.push_back("pressure_difference");
    }
  }
  columns_.push_back("kinetic_energy");
  iterative_ = solver.config().pressure.type == PressureSolverType::amg_cg;
  if (iterative_)
    columns_.push_back("pressure_iterations");
  history_.resize(columns_.size());
  if (settings.analysis == AnalysisKind::periodic) {
    FSI_CHECK(
        std::find(columns_.begin(), columns_.end(), settings.analysis_signal) != columns_.end(),
        "quantities.analysis.signal: '" << settings.analysis_signal
                                        << "' is not a qoi column (columns: " <<
            [&] {
              std::string s;
              for (const auto& c : columns_) s += (s.empty() ? "" : ", ") + c;
              return s;
            }() << ")");
  }
}

const std::vector<double>& FluidQuantities::record(const FluidSolver& solver) {
  row_.clear();
  row_.push_back(solver.time());
  row_.push_back(solver.last_dt());
  if (forces_) {
    for (const BodyForce& f : forces_->compute(solver.reaction())) {
      row_.push_back(f.drag);
      row_.push_back(f.lift);
      if (f.has_coefficients) {
        row_.push_back(f.drag_coefficient);
        row_.push_back(f.lift_coefficient);
      }
    }
  }
  if (probes_) {
    const auto p = probes_->evaluate(solver.kinematic_pressure());
    const double rho = solver.config().fluid.density;
    for (double v : p) row_.push_back(rho * v);
    if (dp_first_ >= 0)
      row_.push_back(rho * (p[dp_first_] - p[dp_second_]));
  }
  row_.push_back(solver.kinetic_energy());
  if (iterative_)
    row_.push_back(solver.pressure_system().solver().stats().last_iterations);
  FSI_ASSERT(row_.size() == columns_.size(), "qoi row size");
  for (std::size_t c = 0; c < row_.size(); ++c) history_[c].push_back(row_[c]);
  return row_;
}

std::span<const double> FluidQuantities::series(const std::string& column) const {
  const auto it = std::find(columns_.begin(), columns_.end(), column);
  FSI_ASSERT(it != columns_.end(), "no qoi column " << column);
  return history_[static_cast<std::size_t>(it - columns_.begin())];
}

PeriodicAnalysis FluidQuantities::periodic() const {
  std::vector<std::span<const double>> signals;
  std::size_t period_signal = 0;
  for (std::size_t c = 0; c < columns_.size(); ++c) {
    if (columns_[c] == settings_.analysis_signal)
      period_signal = c;
    signals.emplace_back(history_[c]);
  }
  return analyse_periodic(history_[0], signals, period_signal, settings_.analysis_periods,
                          settings_.analysis_tolerance);
}

std::vector<std::pair<std::string, double>> FluidQuantities::summary() const {
  std::vector<std::pair<std::string, double>> out;
  if (rows() == 0)
    return out;
  if (settings_.analysis == AnalysisKind::periodic) {
    const PeriodicAnalysis a = periodic();
    out.emplace_back("settled", a.settled ? 1.0 : 0.0);
    out.emplace_back("periods_found", a.periods_found);
    out.emplace_back("frequency", a.frequency);
    out.emplace_back("window_start", a.window_start);
    out.emplace_back("window_end", a.window_end);
    out.emplace_back("period_spread", a.period_spread);
    out.emplace_back("amplitude_spread", a.amplitude_spread);
    for (std::size_t c = 0; c < columns_.size(); ++c) {
      if (is_bookkeeping(columns_[c]) || !a.valid)
        continue;
      const auto& s = a.signals[c];
      out.emplace_back(columns_[c] + "_max", s.max);
      out.emplace_back(columns_[c] + "_min", s.min);
      out.emplace_back(columns_[c] + "_mean", s.mean);
      out.emplace_back(columns_[c] + "_amplitude", s.amplitude);
    }
    // St = f L / U needs a length: a force normalised by an area has none.
    if (settings_.forces.size() == 1 && settings_.forces[0].reference_length) {
      const auto& f = settings_.forces[0];
      out.emplace_back("strouhal", a.frequency * *f.reference_length / *f.reference_velocity);
    }
  } else {
    // Steady (or no analysis): the final values, and how much they still moved over the last
    // tenth of the run (a relative change per that interval).
    const auto& time = history_[0];
    const double t_end = time.back();
    const auto k0 = static_cast<std::size_t>(
        std::lower_bound(time.begin(), time.end(), t_end - 0.1 * (t_end - time.front())) -
        time.begin());
    double change = 0;
    for (std::size_t c = 0; c < columns_.size(); ++c) {
      if (is_bookkeeping(columns_[c]))
        continue;
      const double v = history_[c].back();
      out.emplace_back(columns_[c], v);
      if (columns_[c] != "kinetic_energy" && std::abs(v) > 0) {
        change = std::max(change, std::abs(v - history_[c][k0]) / std::abs(v));
      }
    }
    out.emplace_back("steady_change", change);
  }
  for (const auto& [key, reference] : settings_.references) {
    const auto it =
        std::find_if(out.begin(), out.end(), [&](const auto& e) { return e.first == key; });
    if (it == out.end())
      continue;
    const double value = it->second;
    out.emplace_back(key + "_reference", reference);
    out.emplace_back(key + "_error",
                     reference != 0 ? (value - reference) / std::abs(reference) : value);
  }
  return out;
}

std::vector<std::string> FluidQuantities::report_lines() const {
  std::vector<std::string> lines;
  const auto s = summary();
  auto find = [&](const std::string& key) -> const double* {
    for (const auto& [k, v] : s) {
      if (k == key)
        return &v;
    }
    return nullptr;
  };
  if (settings_.analysis == AnalysisKind::periodic) {
    const PeriodicAnalysis a = periodic();
    std::ostringstream os;
    os << "periodic analysis: " << a.periods_found << " periods found; window [" << a.window_start
       << ", " << a.window_end << "] s, frequency " << a.frequency << " Hz, "
       << (a.settled ? "settled" : "NOT settled: " + a.reason);
    lines.push_back(os.str());
  }
  for (const auto& [key, reference] : settings_.references) {
    std::ostringstream os;
    os.precision(8);
    const double* v = find(key);
    if (!v) {
      os << key << ": not computed (reference " << reference << ")";
    } else {
      os << key << " = " << *v << "   reference " << reference << "   error "
         << 100.0 * (*v - reference) / std::abs(reference) << " %";
    }
    lines.push_back(os.str());
  }
  return lines;
}

}  // namespace fsi::fluid
