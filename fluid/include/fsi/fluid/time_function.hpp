#pragma once
// Scalar functions of time for boundary data: a constant, a table read from CSV (linear between
// points), or a Fourier series; each optionally multiplied by a start-up ramp. A flow rate Q(t), an
// inflow peak velocity U(t) and an outlet pressure p(t) are all TimeFunctions.
#include <filesystem>
#include <string>
#include <vector>

namespace fsi::fluid {

/// @brief Start-up ramp r(t) multiplying a boundary value.
struct Ramp {
  enum class Kind { none, cosine, linear };
  Kind kind = Kind::none;
  double duration = 0.0;  ///< T: the ramp reaches 1 at t = T and stays there
  /// @brief cosine: (1 - cos(pi t / T)) / 2 for t < T (Turek–Hron's start-up); linear: t / T;
  /// none: 1.
  double operator()(double t) const;
};

/// @brief f(t) = ramp(t) * g(t) with g a constant, a piecewise-linear table or a Fourier series.
class TimeFunction {
 public:
  enum class Kind { constant, table, fourier };

  /// @brief g(t) = value.
  static TimeFunction constant(double value);
  /// @brief g linear between (times[k], values[k]); constant beyond the ends unless `periodic`, in
  /// which case t is wrapped into [times.front(), times.back()). `where` prefixes errors. Throws
  /// fsi::common::Error when the sizes differ, fewer than two points are given, the times are not
  /// strictly increasing (naming the first offending row) or a value is not finite.
  static TimeFunction table(std::vector<double> times, std::vector<double> values, bool periodic,
                            const std::string& where);
  /// @brief Read a two-column CSV (time, value; '#' comments and one optional non-numeric header
  /// line allowed) and build table(). Errors name the file and line: a non-number, a wrong column
  /// count, unsorted times.
  static TimeFunction table_from_csv(const std::filesystem::path& file, bool periodic);
  /// @brief g(t) = a0 + sum_k [ cos_k cos(2 pi k t / period) + sin_k sin(2 pi k t / period) ].
  static TimeFunction fourier(double period, double a0, std::vector<double> cos_coefficients,
                              std::vector<double> sin_coefficients, const std::string& where);

  TimeFunction& with_ramp(Ramp ramp) {
    ramp_ = ramp;
    return *this;
  }

  /// @brief f(t) = ramp(t) g(t).
  double operator()(double t) const;
  /// @brief An upper bound of |g| over all t (for time-step estimates before the run).
  double max_abs() const;
  Kind kind() const { return kind_; }
  const Ramp& ramp() const { return ramp_; }

 private:
  Kind kind_ = Kind::constant;
  Ramp ramp_;
  double value_ = 0.0;
  std::vector<double> times_, values_;
  bool periodic_ = false;
  double period_ = 1.0;
  std::vector<double> cos_, sin_;
};

}  // namespace fsi::fluid
