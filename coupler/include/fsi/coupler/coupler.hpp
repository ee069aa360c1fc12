#pragma once
// The coupler's public API in one include: Participant (connect), FluidCoupling, SolidCoupling,
// settings. Protocol: docs/coupling-protocol.md.
#include "fsi/coupler/fluid_coupling.hpp"
#include "fsi/coupler/participant.hpp"
#include "fsi/coupler/settings.hpp"
#include "fsi/coupler/solid_coupling.hpp"
