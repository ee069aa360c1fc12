// Command-line parsing shared by the programs.
#include <gtest/gtest.h>

#include <sstream>

#include "fsi/common/cli.hpp"
#include "fsi/common/error.hpp"

namespace {

using fsi::common::Error;
namespace cli = fsi::common::cli;

std::string error_of(const std::vector<std::string>& args) {
  try {
    cli::parse(args);
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(Cli, ConfigFileAndDefaults) {
  const cli::Options o = cli::parse({"configs/dfg-2d-1/fluid.yaml"});
  EXPECT_EQ(o.config_file, "configs/dfg-2d-1/fluid.yaml");
  EXPECT_TRUE(o.overrides.empty());
  EXPECT_FALSE(o.output_dir.has_value());
  EXPECT_FALSE(o.force);
  EXPECT_FALSE(o.restart_dir.has_value());
  EXPECT_FALSE(o.log_all_ranks);
  EXPECT_EQ(o.log_level, fsi::common::log::Level::info);
  EXPECT_FALSE(o.print_config_reference);
  EXPECT_FALSE(o.help);
}

TEST(Cli, EveryOptionInBothSpellings) {
  const cli::Options o =
      cli::parse({"--set", "time.dt=1e-3", "f.yaml", "--set=mesh.size=0.02", "--output", "out/a",
                  "--force", "--restart=out/b", "--log-all-ranks", "--log-level", "debug"});
  EXPECT_EQ(o.config_file, "f.yaml");
  EXPECT_EQ(o.overrides, (std::vector<std::string>{"time.dt=1e-3", "mesh.size=0.02"}));
  EXPECT_EQ(o.output_dir, std::filesystem::path("out/a"));
  EXPECT_TRUE(o.force);
  EXPECT_EQ(o.restart_dir, std::filesystem::path("out/b"));
  EXPECT_TRUE(o.log_all_ranks);
  EXPECT_EQ(o.log_level, fsi::common::log::Level::debug);
}

TEST(Cli, HelpAndReferenceNeedNoConfigFile) {
  EXPECT_TRUE(cli::parse({"--help"}).help);
  EXPECT_TRUE(cli::parse({"-h"}).help);
  EXPECT_TRUE(cli::parse({"--print-config-reference"}).print_config_reference);
}

TEST(Cli, ValuesMayContainEquals) {
  EXPECT_EQ(cli::parse({"f.yaml", "--set", "a.b=x=y"}).overrides.front(), "a.b=x=y");
}

TEST(Cli, Errors) {
  EXPECT_EQ(
      error_of({}),
      "command line: no config file given (usage: PROGRAM CONFIG.yaml [options]; see --help)");
  EXPECT_EQ(error_of({"f.yaml", "--outptu", "x"}),
            "command line: unknown option '--outptu' (did you mean '--output'?); see --help");
  EXPECT_EQ(error_of({"f.yaml", "--frobnicate"}),
            "command line: unknown option '--frobnicate'; see --help");
  EXPECT_EQ(error_of({"f.yaml", "-x"}), "command line: unknown option '-x'; see --help");
  EXPECT_EQ(error_of({"f.yaml", "--output"}),
            "command line: --output needs a value (--output DIR)");
  EXPECT_EQ(error_of({"f.yaml", "--force=yes"}),
            "command line: --force takes no value (got '--force=yes')");
  EXPECT_EQ(error_of({"f.yaml", "--set", "time.dt"}),
            "command line: --set expects KEY=VALUE, e.g. --set time.dt=1e-3 (got 'time.dt')");
  EXPECT_EQ(error_of({"f.yaml", "g.yaml"}),
            "command line: unexpected argument 'g.yaml' (the config file is already 'f.yaml'; "
            "options start with --)");
  EXPECT_EQ(error_of({"f.yaml", "--log-level", "verbose"}),
            "command line: --log-level must be one of debug, info, warning, error (got "
            "'verbose')");
  EXPECT_EQ(error_of({"f.yaml", "--log-level=warn"}),
            "command line: --log-level must be one of debug, info, warning, error (got 'warn') "
            "(did you mean 'warning'?)");
}

TEST(Cli, HelpTextListsUsageDescriptionAndEveryOption) {
  const std::string help = cli::help_text("fluid", "Solves the Navier-Stokes equations.");
  EXPECT_EQ(help.rfind("usage: fluid CONFIG.yaml [options]\n\nSolves the Navier-Stokes "
                       "equations.\n\noptions:\n",
                       0),
            0u);
  for (const char* option :
       {"--set KEY=VALUE", "--output DIR", "--force", "--restart DIR", "--log-all-ranks",
        "--log-level LEVEL", "--print-config-reference", "--help"}) {
    EXPECT_NE(help.find(std::string("  ") + option), std::string::npos) << option;
  }
  std::istringstream lines(help);
  for (std::string line; std::getline(lines, line);) {
    EXPECT_LE(line.size(), 100u) << line;
  }
}

}  // namespace
