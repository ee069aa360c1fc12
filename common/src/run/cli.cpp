// The command line shared by the fluid and solid programs.
#include "fsi/common/cli.hpp"

#include <sstream>

#include "fsi/common/error.hpp"
#include "fsi/common/suggest.hpp"

namespace fsi::common::cli {
namespace {

struct OptionSpec {
  const char* name;
  const char* value;  // name of the value ("DIR"), or nullptr for a flag
  const char* help;
};

// The one table of options: parsing, suggestions and --help all read it.
constexpr OptionSpec kOptions[] = {
    {"--set", "KEY=VALUE",
     "override a config value before it is read (repeatable; KEY is a dotted path, list items by "
     "index: boundary_conditions.0.value=2; VALUE is YAML: 1e-3, true, [0.2, 0.2])"},
    {"--output", "DIR", "output directory (default: out/<scene>, <scene> = the config's folder)"},
    {"--force", nullptr, "reuse an output directory that holds an earlier run of this program"},
    {"--restart", "DIR", "continue from the restart files in DIR"},
    {"--log-all-ranks", nullptr, "every MPI rank logs, prefixed with its rank (default: rank 0)"},
    {"--log-level", "LEVEL", "debug, info, warning or error (default: info)"},
    {"--print-config-reference", nullptr,
     "print the Markdown reference of every config key and exit"},
    {"--help", nullptr, "print this help and exit (also -h)"},
};

const OptionSpec* find_option(std::string_view name) {
  for (const OptionSpec& option : kOptions) {
    if (name == option.name)
      return &option;
  }
  return nullptr;
}

std::vector<std::string> option_names() {
  std::vector<std::string> names;
  for (const OptionSpec& option : kOptions) names.emplace_back(option.name);
  return names;
}

log::Level parse_level(const std::string& text) {
  if (text == "debug")
    return log::Level::debug;
  if (text == "info")
    return log::Level::info;
  if (text == "warning")
    return log::Level::warning;
  if (text == "error")
    return log::Level::error;
  FSI_FAIL("command line: --log-level must be one of debug, info, warning, error (got '"
           << text << "')" << common::did_you_mean(text, {"debug", "info", "warning", "error"}));
}

void apply(Options& options, const OptionSpec& option, const std::string& value) {
  const std::string_view name = option.name;
  if (name == "--set") {
    const std::size_t equals = value.find('=');
    FSI_CHECK(
        equals != std::string::npos && equals > 0,
        "command line: --set expects KEY=VALUE, e.g. --set time.dt=1e-3 (got '" << value << "')");
    options.overrides.push_back(value);
  } else if (name == "--output") {
    options.output_dir = value;
  } else if (name == "--force") {
    options.force = true;
  } else if (name == "--restart") {
    options.restart_dir = value;
  } else if (name == "--log-all-ranks") {
    options.log_all_ranks = true;
  } else if (name == "--log-level") {
    options.log_level = parse_level(value);
  } else if (name == "--print-config-reference") {
    options.print_config_reference = true;
  } else if (name == "--help") {
    options.help = true;
  }
}

// Words of `text` in lines of at most `width` columns; lines after the first start at `indent`
// (the first line is assumed to be placed there by the caller).
std::string wrap(std::string_view text, std::size_t indent, std::size_t width) {
  std::istringstream words{std::string(text)};
  std::string out;
  std::size_t used = indent;
  for (std::string word; words >> word;) {
    if (used > indent && used + 1 + word.size() > width) {
      out += '\n';
      out.append(indent, ' ');
      used = indent;
    } else if (used > indent) {
      out += ' ';
      ++used;
    }
    out += word;
    used += word.size();
  }
  return out;
}

}  // namespace

Options parse(const std::vector<std::string>& args) {
  Options options;
  bool have_config = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (arg == "-h") {
      options.help = true;
      continue;
    }
    if (arg.rfind("-", 0) != 0 || arg == "-") {
      FSI_CHECK(!have_config, "command line: unexpected argument '"
                                  << arg << "' (the config file is already '"
                                  << options.config_file.string() << "'; options start with --)");
      options.config_file = arg;
      have_config = true;
      continue;
    }
    const std::size_t equals = arg.find('=');
    const std::string name = arg.substr(0, equals);
    const OptionSpec* option = find_option(name);
    FSI_CHECK(option != nullptr, "command line: unknown option '"
                                     << name << "'" << common::did_you_mean(name, option_names())
                                     << "; see --help");
    std::string value;
    if (option->value == nullptr) {
      FSI_CHECK(equals == std::string::npos,
                "command line: " << name << " takes no value (got '" << arg << "')");
    } else if (equals != std::string::npos) {
      value = arg.substr(equals + 1);
    } else {
      FSI_CHECK(i + 1 < args.size(), "command line: " << name << " needs a value (" << name << " "
                                                      << option->value << ")");
      value = args[++i];
    }
    apply(options, *option, value);
  }
  FSI_CHECK(
      have_config || options.help || options.print_config_reference,
      "command line: no config file given (usage: PROGRAM CONFIG.yaml [options]; see --help)");
  return options;
}

Options parse(int argc, const char* const* argv) {
  std::vector<std::string> args;
  for (int i = 1; i < argc; ++i) args.emplace_back(argv[i]);
  return parse(args);
}

std::string help_text(std::string_view program, std::string_view description) {
  constexpr std::size_t width = 100;
  constexpr std::size_t column = 32;  // where option help starts
  std::ostringstream out;
  out << "usage: " << program << " CONFIG.yaml [options]\n\n";
  if (!description.empty())
    out << wrap(description, 0, width) << "\n\n";
  out << "options:\n";
  for (const OptionSpec& option : kOptions) {
    std::string left = std::string("  ") + option.name;
    if (option.value != nullptr)
      left += std::string(" ") + option.value;
    if (left.size() < column) {
      left.append(column - left.size(), ' ');
    } else {
      left += '\n';
      left.append(column, ' ');
    }
    out << left << wrap(option.help, column, width) << "\n";
  }
  return out.str();
}

}  // namespace fsi::common::cli
