// Every validation rule of the config layer, each asserting the whole message: file:line:column,
// key path, value found, what was expected.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>

#include "example_reader.hpp"
#include "fsi/common/config.hpp"
#include "fsi/common/error.hpp"

namespace {

using fsi::common::Error;
using fsi::common::config::Block;
using fsi::common::config::Document;
using fsi::test::example_yaml;
using fsi::test::ExampleConfig;
using fsi::test::read_example;

ExampleConfig read_text(const std::string& yaml, const std::vector<std::string>& overrides = {}) {
  const Document doc = Document::from_string(yaml, "fluid.yaml", overrides);
  return fsi::common::config::read(doc, "fluid", read_example);
}

// The message of the Error that reading `yaml` throws.
std::string error_of(const std::string& yaml, const std::vector<std::string>& overrides = {}) {
  try {
    read_text(yaml, overrides);
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

// The last block of the example.
const char* const kBoundaryConditions =
    "boundary_conditions:\n  - tag: inlet\n    type: velocity\n    value: 2\n  - tag: walls\n"
    "    type: wall\n";

// The example with `from` replaced by `to` (which must occur exactly once).
std::string edited(const std::string& from, const std::string& to) {
  std::string text = example_yaml();
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  EXPECT_EQ(text.find(from, at + 1), std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

TEST(ConfigRules, ValidFileGivesValuesAndDefaults) {
  const ExampleConfig c = read_text(example_yaml());
  EXPECT_EQ(c.mesh_file, "channel.geo");
  EXPECT_EQ(c.dt, 1e-3);
  EXPECT_EQ(c.t_end, 0.5);
  EXPECT_EQ(c.every, 10);
  EXPECT_FALSE(c.verbose);
  EXPECT_EQ(c.fields, (std::vector<std::string>{"velocity", "pressure"}));
  EXPECT_EQ(c.density, 1000.0);
  EXPECT_EQ(c.probe_center, (std::vector<double>{0.2, 0.2}));
  ASSERT_EQ(c.boundaries.size(), 2u);
  EXPECT_EQ(c.boundaries[0].tag, "inlet");
  EXPECT_EQ(c.boundaries[0].type, "velocity");
  EXPECT_EQ(c.boundaries[0].value, 2.0);
  EXPECT_EQ(c.boundaries[0].profile, "parabolic");
  EXPECT_EQ(c.boundaries[1].type, "wall");
}

TEST(ConfigRules, OutOfRange) {
  EXPECT_EQ(error_of(edited("dt: 1e-3", "dt: -1e-3")),
            "fluid.yaml:4:7: time.dt must be > 0 (got -1e-3)");
  EXPECT_EQ(error_of(edited("  t_end: 0.5\n", "  t_end: 0.5\n  every: 0\n")),
            "fluid.yaml:6:10: time.every must be >= 1 and <= 1000 (got 0)");
  EXPECT_EQ(error_of(edited("  t_end: 0.5\n", "  t_end: 0.5\n  every: 1001\n")),
            "fluid.yaml:6:10: time.every must be >= 1 and <= 1000 (got 1001)");
}

TEST(ConfigRules, MissingRequiredKeyNamesTheBlock) {
  EXPECT_EQ(error_of(edited("  dt: 1e-3\n", "")),
            "fluid.yaml:4:3: time.dt is required (time step, s)");
  EXPECT_EQ(error_of(edited("fluid:\n  density: 1000\n", "")),
            "fluid.yaml:1:1: fluid is required (material)");
  EXPECT_EQ(error_of(edited("    type: wall\n", "")),
            "fluid.yaml:12:5: boundary_conditions.1.type is required (kind of condition)");
  EXPECT_EQ(error_of(""), "fluid.yaml: mesh is required (the mesh)");
}

// A typo of a required key hides it: the unknown key and its suggestion come first, with their
// own location, then what is missing (a block key and a value key).
TEST(ConfigRules, AMisspeltRequiredKeyIsNamedBeforeTheMissingOne) {
  EXPECT_EQ(error_of(edited("mesh:\n", "mesj:\n")),
            "fluid.yaml:1:1: unknown key 'mesj' in 'fluid' (did you mean 'mesh'?)\n"
            "fluid.yaml:1:1: mesh is required (the mesh)");
  EXPECT_EQ(error_of(edited("  dt: 1e-3\n", "  dtt: 1e-3\n")),
            "fluid.yaml:4:3: unknown key 'dtt' in 'time' (did you mean 'dt'?)\n"
            "fluid.yaml:4:3: time.dt is required (time step, s)");
  // A key that is no typo of the missing one is left for the block's own unknown-key check.
  EXPECT_EQ(error_of(edited("  dt: 1e-3\n", "  zzz: 1e-3\n")),
            "fluid.yaml:4:3: time.dt is required (time step, s)");
}

// A config is refused before it is walked when its aliases would multiply it: nine nested
// anchors of ten aliases each are 10^9 values (it ran for minutes before the bound).
TEST(ConfigRules, NestedAliasesThatExpandTooFarAreRefused) {
  std::string yaml =
      std::string(example_yaml()) + "laughs:\n  l0: &l0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int level = 1; level <= 9; ++level) {
    yaml += "  l" + std::to_string(level) + ": &l" + std::to_string(level) + " [";
    for (int i = 0; i < 10; ++i)
      yaml += std::string(i ? ", " : "") + "*l" + std::to_string(level - 1);
    yaml += "]\n";
  }
  const auto start = std::chrono::steady_clock::now();
  const std::string message = error_of(yaml);
  // l_k holds 1 + 10 |l_(k-1)| values: l5 (line 20), at 1 111 111, is the first past 10^6.
  EXPECT_EQ(message.rfind("fluid.yaml:20:", 0), 0u) << message;
  EXPECT_NE(message.find("the aliases (*name) expand the config to more than 1000000 values"),
            std::string::npos)
      << message;
  // The refusal must not walk the expansion: generous, it takes about a millisecond.
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5));
  // A few aliases are fine: the expansion of l2 (111 values) stays far below the bound, and the
  // config fails only on its unknown key.
  const std::string small =
      std::string(example_yaml()) + "laughs:\n  a: &a [x, x]\n  b: [*a, *a]\n";
  EXPECT_EQ(error_of(small),
            "fluid.yaml:14:1: unknown key 'laughs' in 'fluid' (expected one of: "
            "boundary_conditions, fluid, mesh, output, probe, time)");
}

TEST(ConfigRules, AConfigLargerThanTheBoundIsRefused) {
  const std::string huge = std::string(example_yaml()) + "# " + std::string(17u << 20, 'x') + "\n";
  const std::string message = error_of(huge);
  EXPECT_EQ(message,
            "fluid.yaml: the config has " + std::to_string(huge.size()) +
                " bytes (expected at most 16777216, 16 MiB: a YAML config, not a data file)");
}

TEST(ConfigRules, UnknownKeySuggestsTheClosestKnownKey) {
  EXPECT_EQ(error_of(edited("  t_end: 0.5\n", "  t_end: 0.5\n  dtt: 1\n")),
            "fluid.yaml:6:3: unknown key 'dtt' in 'time' (did you mean 'dt'?)");
  EXPECT_EQ(error_of(std::string(example_yaml()) + "outptu:\n  verbose: true\n"),
            "fluid.yaml:14:1: unknown key 'outptu' in 'fluid' (did you mean 'output'?)");
  EXPECT_EQ(error_of(edited("  t_end: 0.5\n", "  t_end: 0.5\n  zzz: 1\n")),
            "fluid.yaml:6:3: unknown key 'zzz' in 'time' (expected one of: dt, every, t_end)");
  // A key of another branch is unknown in this one.
  EXPECT_EQ(error_of(edited("    type: wall\n", "    type: wall\n    value: 1\n")),
            "fluid.yaml:14:5: unknown key 'value' in 'boundary_conditions.1' (expected one of: "
            "tag, type)");
}

TEST(ConfigRules, AllUnknownKeysAreReportedInFileOrder) {
  const std::string yaml = std::string("zeta: 1\n") + example_yaml() + "alpha: 2\n";
  EXPECT_EQ(error_of(yaml),
            "fluid.yaml:1:1: unknown key 'zeta' in 'fluid' (expected one of: boundary_conditions, "
            "fluid, mesh, output, probe, time)\n"
            "fluid.yaml:15:1: unknown key 'alpha' in 'fluid' (expected one of: "
            "boundary_conditions, fluid, mesh, output, probe, time)");
}

TEST(ConfigRules, WrongType) {
  EXPECT_EQ(error_of(edited("dt: 1e-3", "dt: abc")),
            "fluid.yaml:4:7: time.dt must be a number (got 'abc')");
  EXPECT_EQ(error_of(edited("  t_end: 0.5\n", "  t_end: 0.5\n  every: 1.5\n")),
            "fluid.yaml:6:10: time.every must be an integer (got '1.5')");
  EXPECT_EQ(error_of(std::string(example_yaml()) + "output:\n  verbose: maybe\n"),
            "fluid.yaml:15:12: output.verbose must be true or false (got 'maybe')");
  EXPECT_EQ(error_of(edited("tag: walls", "tag: [a, b]")),
            "fluid.yaml:12:10: boundary_conditions.1.tag must be a string (got a list)");
  EXPECT_EQ(error_of(edited("time:\n  dt: 1e-3\n  t_end: 0.5\n", "time: 3\n")),
            "fluid.yaml:3:7: time must be a mapping of keys (got '3')");
  EXPECT_EQ(error_of(edited("dt: 1e-3", "dt:")),
            "fluid.yaml:4:3: time.dt must be a number (got an empty value)");
  EXPECT_EQ(error_of(std::string(example_yaml()) + "probe: 0.2\n"),
            "fluid.yaml:14:8: probe must be a list of numbers (got '0.2')");
  EXPECT_EQ(error_of(std::string(example_yaml()) + "probe: [0.2, x]\n"),
            "fluid.yaml:14:14: probe.1 must be a number (got 'x')");
  EXPECT_EQ(error_of(edited(kBoundaryConditions, "boundary_conditions: 4\n")),
            "fluid.yaml:8:22: boundary_conditions must be a list of mappings (got '4')");
}

TEST(ConfigRules, IntegersAreDecimalAndFitInInt) {
  EXPECT_EQ(read_text(edited("  t_end: 0.5\n", "  t_end: 0.5\n  every: 010\n")).every, 10);
  EXPECT_EQ(read_text(edited("  t_end: 0.5\n", "  t_end: 0.5\n  every: +7\n")).every, 7);
  EXPECT_EQ(error_of(edited("  t_end: 0.5\n", "  t_end: 0.5\n  every: 0x10\n")),
            "fluid.yaml:6:10: time.every must be an integer (got '0x10')");
  EXPECT_EQ(error_of(edited("  t_end: 0.5\n", "  t_end: 0.5\n  every: 99999999999\n")),
            "fluid.yaml:6:10: time.every must be an integer (got '99999999999')");
}

TEST(ConfigRules, OneOfViolationSuggests) {
  EXPECT_EQ(error_of(edited("type: wall", "type: wal")),
            "fluid.yaml:13:11: boundary_conditions.1.type must be one of 'velocity', 'wall', "
            "'outlet' (got 'wal'; did you mean 'wall'?)");
  EXPECT_EQ(error_of(edited("type: wall", "type: inlet")),
            "fluid.yaml:13:11: boundary_conditions.1.type must be one of 'velocity', 'wall', "
            "'outlet' (got 'inlet')");
  EXPECT_EQ(error_of(std::string(example_yaml()) + "output:\n  fields: [velocity, presure]\n"),
            "fluid.yaml:15:22: output.fields.1 must be one of 'velocity', 'pressure', "
            "'vorticity' (got 'presure'; did you mean 'pressure'?)");
}

TEST(ConfigRules, NonFiniteNumbersAreRefused) {
  EXPECT_EQ(error_of(edited("dt: 1e-3", "dt: .nan")),
            "fluid.yaml:4:7: time.dt must be a finite number (got .nan)");
  EXPECT_EQ(error_of(edited("dt: 1e-3", "dt: nan")),
            "fluid.yaml:4:7: time.dt must be a finite number (got nan)");
  EXPECT_EQ(error_of(edited("t_end: 0.5", "t_end: .inf")),
            "fluid.yaml:5:10: time.t_end must be a finite number (got .inf)");
  EXPECT_EQ(error_of(std::string(example_yaml()) + "probe: [0.1, -.inf]\n"),
            "fluid.yaml:14:14: probe.1 must be a finite number (got -.inf)");
}

TEST(ConfigRules, SizesAndEmptiness) {
  EXPECT_EQ(error_of(std::string(example_yaml()) + "probe: [1, 2, 3]\n"),
            "fluid.yaml:14:8: probe must have 2 entries (got 3)");
  EXPECT_EQ(error_of(edited("file: channel.geo", "file: \"\"")),
            "fluid.yaml:2:9: mesh.file must not be empty (got '')");
  EXPECT_EQ(error_of(edited(kBoundaryConditions, "boundary_conditions: []\n")),
            "fluid.yaml:8:22: boundary_conditions must have at least one item (one per boundary "
            "tag)");
  EXPECT_EQ(error_of(edited("  - tag: walls\n    type: wall\n", "  - walls\n")),
            "fluid.yaml:12:5: boundary_conditions.1 must be a mapping of keys (got 'walls')");
}

TEST(ConfigRules, CrossKeyCheckIsLocatedAtItsKey) {
  EXPECT_EQ(error_of(edited("t_end: 0.5", "t_end: 1e-4")),
            "fluid.yaml:5:10: time.t_end must be >= time.dt");
}

TEST(ConfigRules, MalformedYamlNamesFileLineAndColumn) {
  EXPECT_EQ(error_of("time:\n  dt: [1, 2\n"),
            "fluid.yaml:3:1: malformed YAML: end of sequence flow not found");
  EXPECT_EQ(error_of("time:\n    dt: 1\n  t_end: 2\n"),
            "fluid.yaml:3:3: malformed YAML: end of map not found");
  EXPECT_EQ(error_of("a: 1\n---\nb: 2\n"),
            "fluid.yaml: holds more than one YAML document (separated by ---; the second begins at "
            "line 3); expected one");
  // yaml-cpp 0.7's LoadAll loops forever on these
  // (tests/badinput/cases/config_fuzz_yaml_hang.yaml).
  EXPECT_EQ(error_of(","), "fluid.yaml:1:1: malformed YAML: ',' outside a [ ] or { } list");
  EXPECT_EQ(error_of("{time: 1},\n"),
            "fluid.yaml:1:10: malformed YAML: ',' outside a [ ] or { } list");
  EXPECT_EQ(error_of("- 1\n- 2\n"),
            "fluid.yaml:1:1: the top level must be a mapping of keys (got a list)");
  EXPECT_EQ(error_of(edited("  t_end: 0.5\n", "  t_end: 0.5\n  dt: 2\n")),
            "fluid.yaml:6:3: duplicate key 'dt' (first written at line 4)");
}

TEST(ConfigRules, MissingFileNamesThePath) {
  const std::filesystem::path missing = "no/such/dir/fluid.yaml";
  try {
    Document::from_file(missing);
    FAIL() << "no Error for a missing file";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("no/such/dir/fluid.yaml: config file not found", 0), 0u)
        << e.what();
  }
}

TEST(ConfigRules, FileErrorsUseThePathGiven) {
  // Inside the test's working directory (the build tree's tests/): unique per build tree.
  const auto dir = std::filesystem::current_path() / "scratch_config" / "rules";
  std::filesystem::create_directories(dir);
  const auto file = dir / "fluid.yaml";
  std::ofstream(file) << edited("dt: 1e-3", "dt: -1e-3");
  try {
    const Document doc = Document::from_file(file);
    fsi::common::config::read(doc, "fluid", read_example);
    FAIL() << "no Error";
  } catch (const Error& e) {
    EXPECT_EQ(e.what(), file.string() + ":4:7: time.dt must be > 0 (got -1e-3)");
  }
  std::filesystem::remove_all(dir);
}

TEST(ConfigRules, BlockAbsentWithOrEmptyTakesDefaults) {
  const auto doc = Document::from_string("output:\n", "x.yaml");
  Block root = doc.root("x");
  const Block output = root.block("output").or_empty();
  EXPECT_EQ(output.get<int>("every").or_default(5), 5);
  const Block missing = root.block("missing").or_empty();
  EXPECT_TRUE(missing.get<std::vector<int>>("ids").or_default({}).empty());
  EXPECT_FALSE(root.block("never").optional().has_value());
  EXPECT_EQ(missing.location(), "x.yaml:1:1");  // an absent block is located at its parent
  root.finish();
}

TEST(ConfigRules, ContainsDoesNotCountAsReading) {
  const auto doc = Document::from_string("a: 1\n", "x.yaml");
  Block root = doc.root("x");
  EXPECT_TRUE(root.contains("a"));
  EXPECT_FALSE(root.contains("b"));
  EXPECT_THROW(root.finish(), Error);
}

// Blocks of user-chosen names (a .geo's parameters): keys() lists what is written, in file order
// with --set additions after; reading each one satisfies finish(), and one left unread does not.
TEST(ConfigRules, KeysListsTheWrittenKeysAndFinishStillChecks) {
  const auto doc = Document::from_string("p: {zeta: 1, alpha: 2}\n", "x.yaml", {"p.mid=3"});
  Block root = doc.root("x");
  const Block p = root.block("p").required();
  EXPECT_EQ(p.keys(), (std::vector<std::string>{"zeta", "alpha", "mid"}));
  EXPECT_TRUE(root.block("absent").or_empty().keys().empty());
  EXPECT_EQ(p.get<double>("zeta").required(), 1.0);
  EXPECT_EQ(p.get<double>("alpha").required(), 2.0);
  try {
    root.finish();
    ADD_FAILURE() << "the unread key 'mid' was not reported";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("--set p.mid=3: unknown key 'mid' in 'p'"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(p.get<double>("mid").required(), 3.0);
  root.finish();
  EXPECT_TRUE(Document::for_reference().root("x").block("p").or_empty().keys().empty());
}

TEST(ConfigRules, ReaderBugsAreInternalErrors) {
  const auto doc = Document::from_string("a: 1\n", "x.yaml");
  Block root = doc.root("x");
  // A default that breaks its own constraint, and constraints the type cannot have.
  EXPECT_THROW(root.get<double>("b").positive().or_default(-1.0), fsi::common::InternalError);
  EXPECT_THROW(root.get<double>("a").one_of({"x"}).required(), fsi::common::InternalError);
  EXPECT_THROW(root.get<std::string>("a").min(0).required(), fsi::common::InternalError);
  EXPECT_THROW(root.variant("kind").or_default("x"), fsi::common::InternalError);
}

}  // namespace
