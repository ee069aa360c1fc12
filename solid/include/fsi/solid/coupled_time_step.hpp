#pragma once
// The solid's side of the time-step agreement: the protocol is the coupler's
// (coupler/time_step_agreement.hpp), the same for both programs.
#include "fsi/coupler/time_step_agreement.hpp"

namespace fsi::solid {

using coupler::agree_time_step;
using coupler::AgreedTimeStep;
using coupler::TimeStepProposal;

}  // namespace fsi::solid
