// The `checkpoint` config block (run_guard.hpp): each key documented where it is read.
#include "fsi/common/config_block.hpp"
#include "fsi/common/run_guard.hpp"

namespace fsi::common {

CheckpointSettings read_checkpoint_settings(config::Block block) {
  CheckpointSettings s;
  s.every_steps = block.get<int>("every_steps")
                      .doc("write a checkpoint after every N-th time step (0: not by step count)")
                      .non_negative()
                      .or_default(0);
  s.every_seconds =
      block.get<double>("every_seconds")
          .unit("s")
          .doc(
              "write a checkpoint when this much wall time has passed since the last one "
              "(0: not by wall time; the ranks agree, the first rank over the limit decides)")
          .non_negative()
          .or_default(0.0);
  s.keep = block.get<int>("keep")
               .doc("number of complete checkpoints kept; older ones are deleted")
               .min(1)
               .or_default(2);
  s.directory = block.get<std::string>("directory")
                    .doc(
                        "checkpoint directory (relative to the working directory); default: "
                        "<run directory>/checkpoints")
                    .or_default("");
  s.on_stop = block.get<bool>("on_stop")
                  .doc("write a checkpoint when SIGINT or SIGTERM stops the run")
                  .or_default(true);
  return s;
}

}  // namespace fsi::common
