#pragma once
// The command line shared by the fluid and solid programs:
//
//   PROGRAM CONFIG.yaml [--set KEY=VALUE]... [--output DIR] [--force] [--restart DIR]
//           [--log-all-ranks] [--log-level LEVEL] [--print-config-reference] [--help]
//
// Parsing needs no MPI and never prints: it returns a struct or throws fsi::common::Error naming
// the offending argument (unknown options get a "did you mean"). main() decides what to do:
//
//   const auto cli = cli::parse(argc, argv);
//   if (cli.help) { std::cout << cli::help_text("fluid", kDescription); return 0; }
//   if (cli.print_config_reference) { std::cout << config::reference_markdown({schema}); return 0;
//   }
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fsi/common/log.hpp"

namespace fsi::common::cli {

/// @brief What the command line asked for.
struct Options {
  std::filesystem::path config_file;                 ///< the positional CONFIG.yaml
  std::vector<std::string> overrides;                ///< each --set KEY=VALUE, in order
  std::optional<std::filesystem::path> output_dir;   ///< --output DIR (default: run_directory.hpp)
  bool force = false;                                ///< --force: reuse an earlier run's directory
  std::optional<std::filesystem::path> restart_dir;  ///< --restart DIR
  bool log_all_ranks = false;                        ///< --log-all-ranks
  log::Level log_level = log::Level::info;           ///< --log-level debug|info|warning|error
  bool print_config_reference = false;  ///< --print-config-reference (no config needed)
  bool help = false;                    ///< --help / -h (no config needed)
};

/// @brief Parse argv[1..argc-1]. Options take their value as the next argument or after '='
///        (`--output DIR`, `--output=DIR`). Throws Error for unknown options (with suggestion), a
///        missing value, a --set without '=', a second positional argument, or a missing config
///        file (unless --help or --print-config-reference).
Options parse(int argc, const char* const* argv);

/// @brief Same, from already split arguments (without the program name).
Options parse(const std::vector<std::string>& args);

/// @brief The --help text: usage line, the program's one-paragraph description, the options.
std::string help_text(std::string_view program, std::string_view description);

}  // namespace fsi::common::cli
