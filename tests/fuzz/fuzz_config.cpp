// libFuzzer target: the config loader. The input is a YAML document; it is parsed
// (config::Document), read with the real fluid.yaml and solid.yaml readers (unknown keys, types,
// ranges, variants, cross-key checks) and printed back as resolved YAML.
//
// fsi::common::Error is the expected outcome of bad input and is swallowed. Anything else that
// escapes (an InternalError, a yaml-cpp or std exception, a crash, a sanitizer report) is a bug the
// fuzzer reports: a user must only ever see a located Error.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fsi/common/config.hpp"
#include "fsi/common/error.hpp"
#include "fsi/fluid/fluid_config.hpp"
#include "fsi/solid/solid_config.hpp"

namespace {

template <class Reader>
void read_with(std::string_view yaml, const char* root, Reader reader) {
  try {
    const auto doc = fsi::common::config::Document::from_string(yaml, "fuzz.yaml");
    fsi::common::config::read(doc, root, reader);
    (void)doc.resolved_yaml();
  } catch (const fsi::common::Error&) {
    // A located user error: the intended answer to bad input.
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view yaml(reinterpret_cast<const char*>(data), size);
  // Config files name other files (meshes, flow tables) relative to themselves: a fuzzed path must
  // not reach outside a scratch name, hence the made-up config path.
  read_with(yaml, "fluid", [](fsi::common::config::Block& root) {
    (void)fsi::fluid::read_fluid_config(root, "fuzz-scratch/fluid.yaml");
  });
  read_with(yaml, "solid", [](fsi::common::config::Block& root) {
    (void)fsi::solid::read_solid_config(root, "fuzz-scratch/solid.yaml");
  });
  return 0;
}
