#pragma once
// Statistics of the periodic state of a coupled run, as Turek & Hron define them
// (Turek & Hron 2006; docs/validation.md): over the last full periods of a signal,
//   mean = (max + min) / 2,  amplitude = (max - min) / 2,  frequency = 1 / period.
//
// The window is detected, never hand-picked:
//  1. the midline m = (max + min) / 2 of the samples in the signal's tail (its last third by
//     default, in time) is crossed upwards once per period (crossing times by linear interpolation
//     between samples); a crossing counts only after the signal has gone below m - hysteresis *
//     (max - min) since the previous one, so noise near the midline cannot split a period;
//  2. each period k between two crossings has an amplitude A_k = (max_k - min_k) / 2;
//  3. the state is periodic when the last two periods' amplitudes agree with the two before within
//     `tolerance` (relative): |A_n - A_{n-2}| <= tol A_n and |A_{n-1} - A_{n-3}| <= tol A_{n-1};
//  4. the statistics are taken over the last `window_periods` periods (default 2); the extrema are
//     refined by a parabola through the three samples around each.
// A signal that never becomes periodic still gets statistics over its last periods, marked
// `periodic = false` with the reason, so a run that was too short says so instead of passing.
//
// Forces of an immersed body carry high-frequency content the displacement does not: the flag's
// force is the difference of the spread elastic force and the inertia m a, with a differenced from
// the interpolated velocity, and both jump as the coupling points cross fluid cells (on FSI3 at
// 7.5 mm, components near 90 and 120 Hz of 45 N beside a 138 N fundamental at 5.2 Hz). Their max
// and min measure that noise, not the flow. harmonic_signal_statistics() therefore takes the
// force's statistics over the *tip's* periodic window, from the force's first K harmonics of the
// tip's frequency: the Fourier projection onto cos/sin(2 pi k t / T), k = 0..K, over whole periods
// T (trapezoidal rule on the samples). It keeps the periodic part up to harmonic K and drops what
// lies above; content at frequencies that are not multiples of 1 / (window length) leaks a little
// into the kept coefficients (tests/fsi/statistics_test.cpp measures how much). Mean, amplitude
// and frequency are then those of the reconstruction, by the same rules as above.
#include <span>
#include <string>
#include <vector>

namespace fsi::postprocess {

struct PeriodicSettings {
  double tolerance = 0.02;   ///< relative agreement of period amplitudes (step 3)
  int window_periods = 2;    ///< periods the statistics are taken over (step 4)
  double hysteresis = 0.05;  ///< fraction of the range a crossing must clear (step 1)
  /// The tail of the record (a fraction of its duration) whose range gives the midline (step 1).
  double midline_fraction = 1.0 / 3.0;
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
  /// Upward midline crossings (s), the period boundaries; the base of harmonic statistics.
  std::vector<double> crossings;
  /// Harmonic statistics only: RMS of the signal minus its reconstruction over the window (what
  /// the filter removed), and the raw samples' (max + min) / 2 and (max - min) / 2 there.
  double residual_rms = 0.0;
  double raw_mean = 0.0, raw_amplitude = 0.0;
};

/// @brief Statistics of y(t) (t strictly increasing, same size as y) over its detected periodic
/// window; see the file comment. Used by the coupled run's tip displacement and the standalone
/// fluid's shedding analysis (periodic_analysis.hpp) as set by default, and by the standalone
/// solid's tip statistics (solid/periodic_statistics.hpp) with hysteresis 0.125 and the midline of
/// the record's second half.
PeriodicSignalStatistics periodic_signal_statistics(std::span<const double> t,
                                                    std::span<const double> y,
                                                    const PeriodicSettings& settings = {});

/// @brief Smallest and largest value of a signal over a window, each refined by the parabola
/// through the three samples around it (step 4).
struct SignalRange {
  double min = 0.0, max = 0.0;
};

/// @brief The refined range of y over the samples with t in [t_begin, t_end] (at least one): the
/// other signals' statistics over the window a period signal set.
SignalRange window_range(std::span<const double> t, std::span<const double> y, double t_begin,
                         double t_end);

struct HarmonicSettings {
  int harmonics = 10;       ///< K: harmonics of the base frequency kept
  int window_periods = 2;   ///< base periods the statistics are taken over
  double tolerance = 0.02;  ///< periodic when the window's amplitude agrees with the one before
  /// Reconstruction points per base period for max and min (at least 40 per period of harmonic K).
  int samples_per_period = 400;
};

/// @brief Statistics of y(t) from its first K harmonics over the last `window_periods` periods
/// delimited by `base_crossings` (the crossings of the signal that sets the period, e.g. the tip's
/// y displacement, on the same time axis: every crossing used must lie in [t.front(), t.back()]).
/// Frequency: that of the strongest harmonic k >= 1. Periodic: the reconstruction's amplitude over
/// the window agrees with that over the window_periods periods before within `tolerance` (needs 2
/// window_periods + 1 crossings). See the file comment.
PeriodicSignalStatistics harmonic_signal_statistics(std::span<const double> t,
                                                    std::span<const double> y,
                                                    std::span<const double> base_crossings,
                                                    const HarmonicSettings& settings = {});

}  // namespace fsi::postprocess
