#pragma once
// Statistics of the periodic state of a coupled run, as Turek & Hron define them
// (shared/reference/turek_hron.yaml): over the last full periods of a signal,
//   mean = (max + min) / 2,  amplitude = (max - min) / 2,  frequency = 1 / period.
//
// The window is detected, never hand-picked:
//  1. the midline m = (max + min) / 2 of the last third of the signal is crossed upwards once per
//     period (crossing times by linear interpolation between samples); a crossing counts only
//     after the signal has gone below m - hysteresis * (max - min) since the previous one, so noise
//     near the midline cannot split a period;
//  2. each period k between two crossings has an amplitude A_k = (max_k - min_k) / 2;
//  3. the state is periodic when the last two periods' amplitudes agree with the two before within
//     `tolerance` (relative): |A_n - A_{n-2}| <= tol A_n and |A_{n-1} - A_{n-3}| <= tol A_{n-1};
//  4. the statistics are taken over the last `window_periods` periods (default 2); the extrema are
//     refined by a parabola through the three samples around each.
// A signal that never becomes periodic still gets statistics over its last periods, marked
// `periodic = false` with the reason, so a run that was too short says so instead of passing.
#include <span>
#include <string>

namespace fsi::fluid {

struct PeriodicSettings {
  double tolerance = 0.02;   ///< relative agreement of period amplitudes (step 3)
  int window_periods = 2;    ///< periods the statistics are taken over (step 4)
  double hysteresis = 0.05;  ///< fraction of the range a crossing must clear (step 1)
};

struct PeriodicSignalStatistics {
  bool valid = false;     ///< false: fewer than window_periods + 1 crossings (no statistics)
  bool periodic = false;  ///< step 3 holds
  double mean = 0.0;
  double amplitude = 0.0;
  double frequency = 0.0;                       ///< Hz
  int periods = 0;                              ///< full periods found in the signal
  double window_start = 0.0, window_end = 0.0;  ///< s
  /// Largest relative change of amplitude found by step 3 (how far from periodic).
  double amplitude_change = 0.0;
  std::string reason;  ///< why not valid / not periodic
};

/// @brief Statistics of y(t) (t strictly increasing, same size as y) over its detected periodic
/// window; see the file comment.
PeriodicSignalStatistics periodic_signal_statistics(std::span<const double> t,
                                                    std::span<const double> y,
                                                    const PeriodicSettings& settings = {});

}  // namespace fsi::fluid
