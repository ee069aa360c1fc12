// The relaxed extra inertia (rho_s - rho_f) of a coupled solid (derivation in the header).
#include "fsi/solid/coupled_extra_inertia.hpp"

#include <algorithm>

#include "fsi/common/error.hpp"

namespace fsi::solid {

ExtraInertia::ExtraInertia(std::span<const double> lumped_mass, std::span<const char> prescribed,
                           double solid_density, double fluid_density) {
  FSI_CHECK(solid_density > 0.0 && fluid_density > 0.0,
            "extra inertia: densities must be > 0 (solid " << solid_density << ", fluid "
                                                           << fluid_density << " kg/m^3)");
  FSI_CHECK(lumped_mass.size() == prescribed.size(),
            "extra inertia: " << lumped_mass.size() << " masses for " << prescribed.size()
                              << " unknowns");
  excess_fraction_ = 1.0 - fluid_density / solid_density;
  relaxation_ = std::min(1.0, fluid_density / solid_density);
  active_ = solid_density != fluid_density;
  excess_mass_.resize(lumped_mass.size());
  for (std::size_t i = 0; i < lumped_mass.size(); ++i) {
    excess_mass_[i] = prescribed[i] ? 0.0 : excess_fraction_ * lumped_mass[i];
  }
  previous_velocity_.assign(lumped_mass.size(), 0.0);
  acceleration_.assign(lumped_mass.size(), 0.0);
  force_.assign(lumped_mass.size(), 0.0);
}

void ExtraInertia::restore(std::span<const double> previous_velocity,
                           std::span<const double> force) {
  FSI_CHECK(previous_velocity.size() == excess_mass_.size() && force.size() == excess_mass_.size(),
            "extra inertia restart: " << previous_velocity.size() << " velocities and "
                                      << force.size() << " forces for " << excess_mass_.size()
                                      << " unknowns");
  std::copy(previous_velocity.begin(), previous_velocity.end(), previous_velocity_.begin());
  std::copy(force.begin(), force.end(), force_.begin());
}

void ExtraInertia::update(std::span<const double> velocity, double dt) {
  FSI_ASSERT(velocity.size() == excess_mass_.size(),
             "velocity has " << velocity.size() << " values for " << excess_mass_.size());
  FSI_ASSERT(dt > 0.0, "dt " << dt);
  const double w = relaxation_;
  for (std::size_t i = 0; i < excess_mass_.size(); ++i) {
    acceleration_[i] = excess_mass_[i] == 0.0 ? 0.0 : (velocity[i] - previous_velocity_[i]) / dt;
    previous_velocity_[i] = velocity[i];
    if (active_)
      force_[i] = (1.0 - w) * force_[i] - w * excess_mass_[i] * acceleration_[i];
  }
}

}  // namespace fsi::solid
