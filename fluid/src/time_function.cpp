// Time functions for boundary data: constant, CSV table, Fourier series, start-up ramps.
#include "fsi/fluid/time_function.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include "fsi/common/error.hpp"

namespace fsi::fluid {

double Ramp::operator()(double t) const {
  if (kind == Kind::none || t >= duration)
    return 1.0;
  if (t <= 0.0)
    return 0.0;
  if (kind == Kind::linear)
    return t / duration;
  return 0.5 * (1.0 - std::cos(std::numbers::pi * t / duration));
}

TimeFunction TimeFunction::constant(double value) {
  TimeFunction f;
  f.kind_ = Kind::constant;
  f.value_ = value;
  return f;
}

TimeFunction TimeFunction::table(std::vector<double> times, std::vector<double> values,
                                 bool periodic, const std::string& where) {
  FSI_CHECK(times.size() == values.size(),
            where << ": " << times.size() << " times but " << values.size() << " values");
  FSI_CHECK(times.size() >= 2,
            where << ": a table needs at least two points (got " << times.size() << ")");
  for (std::size_t k = 0; k < times.size(); ++k) {
    FSI_CHECK(
        std::isfinite(times[k]) && std::isfinite(values[k]),
        where << ": row " << k + 1 << " is not finite (" << times[k] << ", " << values[k] << ")");
    FSI_CHECK(k == 0 || times[k] > times[k - 1],
              where << ": times must be strictly increasing, but row " << k + 1
                    << " has t = " << times[k] << " after t = " << times[k - 1]);
  }
  TimeFunction f;
  f.kind_ = Kind::table;
  f.times_ = std::move(times);
  f.values_ = std::move(values);
  f.periodic_ = periodic;
  return f;
}

namespace {

bool parse_number(std::string_view text, double& value) {
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.front())))
    text.remove_prefix(1);
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back())))
    text.remove_suffix(1);
  if (!text.empty() && text.front() == '+')
    text.remove_prefix(1);
  if (text.empty())
    return false;
  const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
  return result.ec == std::errc() && result.ptr == text.data() + text.size();
}

}  // namespace

TimeFunction TimeFunction::table_from_csv(const std::filesystem::path& file, bool periodic) {
  std::ifstream in(file);
  FSI_CHECK(in, file.string() << ": cannot open the flow-rate table");
  std::vector<double> times, values;
  std::string line;
  int line_number = 0;
  bool header_seen = false;
  while (std::getline(in, line)) {
    ++line_number;
    const auto hash = line.find('#');
    if (hash != std::string::npos)
      line.erase(hash);
    if (line.find_first_not_of(" \t\r") == std::string::npos)
      continue;
    std::vector<std::string> fields;
    std::stringstream ss(line);
    for (std::string field; std::getline(ss, field, ',');) fields.push_back(field);
    double t = 0, v = 0;
    const bool numeric =
        fields.size() == 2 && parse_number(fields[0], t) && parse_number(fields[1], v);
    bool any_numeric = false;
    for (const auto& field : fields) {
      double scratch = 0;
      any_numeric = any_numeric || parse_number(field, scratch);
    }
    if (!any_numeric && !header_seen && times.empty()) {
      header_seen = true;  // one header line of names ("time,flow_rate") before the first row
      continue;
    }
    FSI_CHECK(fields.size() == 2, file.string() << ":" << line_number << ": expected 2 columns "
                                                << "(time, value), got " << fields.size());
    FSI_CHECK(numeric, file.string() << ":" << line_number << ": not a number in '" << line
                                     << "' (expected time, value)");
    FSI_CHECK(times.empty() || t > times.back(),
              file.string() << ":" << line_number << ": times must be strictly increasing, but t = "
                            << t << " follows t = " << times.back());
    times.push_back(t);
    values.push_back(v);
  }
  return table(std::move(times), std::move(values), periodic, file.string());
}

TimeFunction TimeFunction::fourier(double period, double a0, std::vector<double> cos_coefficients,
                                   std::vector<double> sin_coefficients, const std::string& where) {
  FSI_CHECK(std::isfinite(period) && period > 0,
            where << ": the Fourier period must be > 0 (got " << period << ")");
  TimeFunction f;
  f.kind_ = Kind::fourier;
  f.period_ = period;
  f.value_ = a0;
  f.cos_ = std::move(cos_coefficients);
  f.sin_ = std::move(sin_coefficients);
  return f;
}

double TimeFunction::operator()(double t) const {
  double g = value_;
  if (kind_ == Kind::table) {
    double s = t;
    const double t0 = times_.front(), t1 = times_.back();
    if (periodic_)
      s = t0 + std::fmod(std::fmod(t - t0, t1 - t0) + (t1 - t0), t1 - t0);
    if (s <= t0) {
      g = values_.front();
    } else if (s >= t1) {
      g = values_.back();
    } else {
      const auto k = static_cast<std::size_t>(std::upper_bound(times_.begin(), times_.end(), s) -
                                              times_.begin());
      const double w = (s - times_[k - 1]) / (times_[k] - times_[k - 1]);
      g = (1 - w) * values_[k - 1] + w * values_[k];
    }
  } else if (kind_ == Kind::fourier) {
    const double omega = 2.0 * std::numbers::pi / period_;
    for (std::size_t k = 0; k < cos_.size(); ++k) g += cos_[k] * std::cos(omega * (k + 1) * t);
    for (std::size_t k = 0; k < sin_.size(); ++k) g += sin_[k] * std::sin(omega * (k + 1) * t);
  }
  return ramp_(t) * g;
}

double TimeFunction::max_abs() const {
  double m = std::abs(value_);
  if (kind_ == Kind::table) {
    m = 0;
    for (double v : values_) m = std::max(m, std::abs(v));
  } else if (kind_ == Kind::fourier) {
    for (double v : cos_) m += std::abs(v);
    for (double v : sin_) m += std::abs(v);
  }
  return m;
}

}  // namespace fsi::fluid
