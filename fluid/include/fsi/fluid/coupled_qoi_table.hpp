#pragma once
// Joining the two programs' time series into the coupled run's qoi.csv and summary.
//
// The hydrodynamic force on the immersed body (Turek-Hron: cylinder + flag, "forces on the whole
// fluid-wetted body") is not one program's number. From the fluid's momentum balance, with f_s the
// solid forces spread into the fluid (S conserves their sum exactly, eq. 52) and the fluid inside
// the solid region moving with the solid:
//   F_body = F_rigid - sum_A f_s,A + rho_f V a_cm,
// F_rigid the reaction at the rigid part's Dirichlet nodes (fluid: forces.hpp; it includes what
// f_s puts on those nodes), V a_cm = sum_A (m_A / rho_s) a_A the solid's volume times its mean
// acceleration. The fluid program records F_rigid (fluid-qoi.csv); the solid records the flag part
// -sum f_s + (rho_f/rho_s) sum m a (solid-qoi.csv, columns flag_drag, flag_lift). The fluid sums
// them at the end, on its own sample times (the solid's series is interpolated linearly; both
// programs sample at multiples of the same dt, so with equal output.qoi_every it is exact).
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace fsi::fluid {

/// @brief A qoi.csv read back: a header row of names and one row of numbers per sample.
struct QoiTable {
  std::filesystem::path file;
  std::vector<std::string> names;
  std::vector<std::vector<double>> columns;  ///< columns[j][i]: column j at row i

  /// Column by name; throws fsi::common::Error naming the file and the columns it has.
  const std::vector<double>& column(const std::string& name) const;
  bool has(const std::string& name) const;
  std::size_t rows() const { return columns.empty() ? 0 : columns.front().size(); }
};

/// @brief Read a CSV written by common's QoiWriter (header row, then numbers; "nan"/"inf"
/// accepted; lines starting with '#' are comments, e.g. in stored references). Throws
/// fsi::common::Error naming file:line for a missing file, a row of the wrong length or a field
/// that is not a number.
QoiTable read_qoi_table(const std::filesystem::path& file);

/// @brief y sampled at t, interpolated linearly onto `at` (values outside [t.front(), t.back()]
/// take the end value). t strictly increasing.
std::vector<double> resample(std::span<const double> t, std::span<const double> y,
                             std::span<const double> at);

}  // namespace fsi::fluid
