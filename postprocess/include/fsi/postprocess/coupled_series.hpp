#pragma once
// The coupled run's joined series (qoi.csv): the fluid's fluid-qoi.csv and the solid's
// solid-qoi.csv (solid_series.hpp) on the fluid's times.
//
// The hydrodynamic force on the immersed body (Turek-Hron: cylinder + flag, "forces on the whole
// fluid-wetted body") is not one program's number. From the fluid's momentum balance, with f_s the
// solid forces spread into the fluid (S conserves their sum exactly, eq. 52) and the fluid inside
// the solid region moving with the solid:
//   F_body = F_rigid - sum_A f_s,A + rho_f V a_cm,
// F_rigid the reaction at the rigid part's Dirichlet nodes (fluid: forces.hpp; it includes what
// f_s puts on those nodes), V a_cm = sum_A (m_A / rho_s) a_A the solid's volume times its mean
// acceleration. The fluid program records F_rigid (fluid-qoi.csv); the solid records the flag part
// -sum f_s + (rho_f/rho_s) sum m a (solid-qoi.csv, columns flag_drag, flag_lift). The
// post-processing sums them at the end of the run, on its own sample times (the solid's series is
// interpolated linearly; both programs sample at multiples of the same dt, so with equal
// output.qoi_every it is exact).
#include <filesystem>

#include "fsi/postprocess/qoi_table.hpp"

namespace fsi::postprocess {

/// @brief The fluid's series inside a coupled run's directory: time, body_drag, body_lift (the
/// rigid part's reaction), ...
inline constexpr const char* kFluidSeriesFile = "fluid-qoi.csv";

/// @brief The columns of qoi.csv from a run directory's two series, on the fluid's times: time,
/// tip_x, tip_y (when the solid records a point), drag and lift on the whole body (the rigid
/// part's reaction from the fluid + the flag's force from the solid), flag_drag, flag_lift,
/// body_drag, body_lift. Without solid-qoi.csv (the solid wrote elsewhere) it warns and gives the
/// rigid part's forces only. Works on a run still going or stopped: the rows written so far.
QoiTable join_coupled_series(const std::filesystem::path& run_dir);

}  // namespace fsi::postprocess
