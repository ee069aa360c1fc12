#pragma once
// The config reference: every key a program reads, recorded by running its reader in document mode
// (see config_block.hpp), rendered as Markdown for `--print-config-reference` and docs/config.md.
//
//   const config::Schema fluid_schema{"fluid", "fluid.yaml: the Navier-Stokes solver",
//                                     [](config::Block& root) { (void)read_fluid_config(root); }};
//   if (cli.print_config_reference) { std::cout << config::reference_markdown({fluid_schema}); }
//
// docs/config.md concatenates the references of the programs listed in the CMake global property
// FSI_CONFIG_REFERENCE_PROGRAMS (see tests/config/CMakeLists.txt); the test
// config_reference_uptodate fails when it is stale and prints the command that regenerates it.
#include <functional>
#include <string>
#include <vector>

#include "fsi/common/config_block.hpp"

namespace fsi::common::config {

/// @brief One documented key, as recorded in document mode.
struct KeyReference {
  std::string path;  ///< "time.dt", "boundary_conditions[].type"
  std::string type;  ///< "number", "integer", "bool", "string", "list of numbers", "block", ...
  std::string requirement;  ///< "required", "optional", or the default value as YAML text
  std::string allowed;      ///< constraint text: "> 0", ">= 1 and <= 10", "one of: wall, slip"
  std::string unit;         ///< "s", "m/s", or empty
  std::string doc;          ///< one-line description
  std::string condition;    ///< variant branch it belongs to: "type = velocity" (empty: always)

  friend bool operator==(const KeyReference&, const KeyReference&) = default;
};

/// @brief A program's top-level reader, registered for its config reference.
struct Schema {
  std::string program;                 ///< "fluid": section title, root block name in messages
  std::string description;             ///< one paragraph shown under the title
  std::function<void(Block&)> reader;  ///< the reader the program runs on its config file
};

/// @brief Run `schema.reader` in document mode and return the keys it declared, in reading order.
std::vector<KeyReference> collect_reference(const Schema& schema);

/// @brief Markdown for one or more programs: a "## program" section with a table of keys each.
std::string reference_markdown(const std::vector<Schema>& schemas);

}  // namespace fsi::common::config
