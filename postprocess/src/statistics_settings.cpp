// The statistics keys of the fluid.yaml `coupling:` block (statistics_settings.hpp): each key is
// documented here, where it is read.
#include "fsi/postprocess/statistics_settings.hpp"

namespace fsi::postprocess {
namespace {

/// The summary keys a `reference:` block may give (run_statistics.hpp, summary.yaml).
const char* const kReferenceKeys[] = {"tip_x_mean", "tip_x_amplitude", "tip_x_frequency",
                                      "tip_y_mean", "tip_y_amplitude", "tip_y_frequency",
                                      "drag_mean",  "drag_amplitude",  "drag_frequency",
                                      "lift_mean",  "lift_amplitude",  "lift_frequency"};

}  // namespace

StatisticsSettings read_statistics_settings(common::config::Block b) {
  StatisticsSettings s;
  s.periodic_tolerance = b.get<double>("periodic_tolerance")
                             .doc(
                                 "the state is periodic when the last two periods' amplitudes "
                                 "agree with the two before within this fraction (drag and lift "
                                 "with force_harmonics > 0: when their amplitude over the tip's "
                                 "last two periods agrees with that over the two before)")
                             .positive()
                             .less_than(1.0)
                             .or_default(s.periodic_tolerance);
  s.force_harmonics =
      b.get<int>("force_harmonics")
          .doc(
              "drag and lift statistics from their first N harmonics of the tip's y frequency, "
              "over the tip's periodic window: removes the high-frequency content the immersed "
              "coupling adds to forces (0: max and min of the raw signal)")
          .min(0)
          .max(100)
          .or_default(s.force_harmonics);
  common::config::Block reference =
      b.block("reference")
          .doc(
              "reference values of summary keys, printed beside the results (summary.yaml gets "
              "<key>_error, relative)")
          .or_empty();
  for (const char* key : kReferenceKeys) {
    if (auto value = reference.get<double>(key).doc("reference value").optional()) {
      s.reference[key] = *value;
    }
  }
  return s;
}

}  // namespace fsi::postprocess
