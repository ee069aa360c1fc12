#pragma once
// Statistics of a periodic flow (vortex shedding) over periods detected from the signal itself, by
// the periodic statistics of fsi::postprocess (periodic_statistics.hpp, which has the rules):
//
//  1. The period signal (the lift) is crossed upwards at its midline once per period; a crossing
//     counts only after the signal went 5 % of its range below the midline since the previous one.
//  2. The flow has settled when the last K periods agree: (max T - min T) / mean T <= tol and the
//     half ranges A_k = (max_k - min_k)/2 of the period signal in each period agree likewise.
//  3. Every signal's min, max, mean = (max + min)/2 and amplitude = (max - min)/2 (the Turek–Hron
//     convention) are taken over those K periods, extrema refined by a parabola through the three
//     samples around them; the frequency is K / (duration of the K periods).
// A record that never settles still gets statistics over its last K periods, with settled = false
// and the reason, so that a run too short says so instead of passing.
#include <span>
#include <string>
#include <vector>

namespace fsi::fluid {

struct WindowStatistics {
  double min = 0.0, max = 0.0;
  double mean = 0.0;       ///< (max + min) / 2
  double amplitude = 0.0;  ///< (max - min) / 2
};

struct PeriodicAnalysis {
  bool valid = false;    ///< at least K full periods were found
  bool settled = false;  ///< step 2 holds
  std::string reason;    ///< why not valid / not settled
  int periods_found = 0;
  double frequency = 0.0;  ///< Hz
  double window_start = 0.0, window_end = 0.0;
  double period_spread = 0.0, amplitude_spread = 0.0;  ///< the relative spreads of step 2
  std::vector<WindowStatistics> signals;               ///< one per input signal
};

/// @brief Analyse the signals (each the same length as t, t strictly increasing) with periods taken
/// from signals[period_signal]; K = periods, tol = tolerance.
PeriodicAnalysis analyse_periodic(std::span<const double> t,
                                  const std::vector<std::span<const double>>& signals,
                                  std::size_t period_signal, int periods, double tolerance);

}  // namespace fsi::fluid
