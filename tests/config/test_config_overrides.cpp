// --set overrides: applied before reading, located as "--set ..." in messages.
#include <gtest/gtest.h>

#include "example_reader.hpp"
#include "fsi/common/config.hpp"
#include "fsi/common/error.hpp"

namespace {

using fsi::common::Error;
using fsi::common::config::Document;
using fsi::test::example_yaml;
using fsi::test::ExampleConfig;
using fsi::test::read_example;

ExampleConfig read_with(const std::vector<std::string>& overrides) {
  const Document doc = Document::from_string(example_yaml(), "fluid.yaml", overrides);
  return fsi::common::config::read(doc, "fluid", read_example);
}

std::string error_with(const std::vector<std::string>& overrides) {
  try {
    read_with(overrides);
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(ConfigOverrides, ReplaceValuesInBlocksAndListItems) {
  const ExampleConfig c = read_with({"time.dt=2e-3", "boundary_conditions.0.value=3",
                                     "boundary_conditions.0.profile=uniform", "probe=[0.5, 0.1]"});
  EXPECT_EQ(c.dt, 2e-3);
  EXPECT_EQ(c.boundaries[0].value, 3.0);
  EXPECT_EQ(c.boundaries[0].profile, "uniform");
  EXPECT_EQ(c.probe_center, (std::vector<double>{0.5, 0.1}));
}

TEST(ConfigOverrides, CreateBlocksAndKeysTheFileOmits) {
  const ExampleConfig c = read_with({"output.verbose=true", "time.every=5"});
  EXPECT_TRUE(c.verbose);
  EXPECT_EQ(c.every, 5);
}

TEST(ConfigOverrides, LaterOverridesWin) {
  EXPECT_EQ(read_with({"time.dt=2e-3", "time.dt=4e-3"}).dt, 4e-3);
}

TEST(ConfigOverrides, BadValuesAreLocatedAtTheArgument) {
  EXPECT_EQ(error_with({"time.dt=-1"}), "--set time.dt=-1: time.dt must be > 0 (got -1)");
  EXPECT_EQ(error_with({"time.dt=abc"}), "--set time.dt=abc: time.dt must be a number (got 'abc')");
  EXPECT_EQ(error_with({"time.dt="}),
            "--set time.dt=: time.dt must be a number (got an empty value)");
  EXPECT_EQ(error_with({"probe=[0.5, x]"}),
            "--set probe=[0.5, x]: probe.1 must be a number (got 'x')");
  EXPECT_EQ(error_with({"boundary_conditions.1.type=wal"}),
            "--set boundary_conditions.1.type=wal: boundary_conditions.1.type must be one of "
            "'velocity', 'wall', 'outlet' (got 'wal'; did you mean 'wall'?)");
}

TEST(ConfigOverrides, UnknownKeysSayTheyCameFromSet) {
  EXPECT_EQ(error_with({"time.dtt=1"}),
            "--set time.dtt=1: unknown key 'dtt' in 'time' (did you mean 'dt'?)");
  EXPECT_EQ(error_with({"tme.dt=1"}),
            "--set tme.dt=1: unknown key 'tme' in 'fluid' (did you mean 'time'?)");
  EXPECT_EQ(error_with({"boundary_conditions.1.value=1"}),
            "--set boundary_conditions.1.value=1: unknown key 'value' in 'boundary_conditions.1' "
            "(expected one of: tag, type)");
}

TEST(ConfigOverrides, ArgumentsThatCannotApply) {
  EXPECT_EQ(error_with({"noequals"}), "--set noequals: expected KEY=VALUE (e.g. time.dt=1e-3)");
  EXPECT_EQ(error_with({"=1"}), "--set =1: expected KEY=VALUE (e.g. time.dt=1e-3)");
  EXPECT_EQ(error_with({"time..dt=1"}),
            "--set time..dt=1: empty key name in 'time..dt' (expected KEY.KEY...=VALUE, e.g. "
            "time.dt=1e-3)");
  EXPECT_EQ(error_with({"boundary_conditions.5.value=3"}),
            "--set boundary_conditions.5.value=3: 'boundary_conditions' is a list of 2 items; '5' "
            "is not an index in 0..1");
  EXPECT_EQ(error_with({"boundary_conditions.first.value=3"}),
            "--set boundary_conditions.first.value=3: 'boundary_conditions' is a list of 2 items; "
            "'first' is not an index in 0..1");
  EXPECT_EQ(error_with({"time.dt.x=1"}),
            "--set time.dt.x=1: 'time.dt' holds a value, not keys (got '1e-3')");
  EXPECT_EQ(
      error_with({"time.dt=[1,"}).rfind("--set time.dt=[1,: cannot read value '[1,' as YAML: ", 0),
      0u);
}

TEST(ConfigOverrides, ReplacingABlockByAValueIsAnErrorOfTheReader) {
  EXPECT_EQ(error_with({"time=1"}), "--set time=1: time must be a mapping of keys (got '1')");
}

TEST(ConfigOverrides, OverridesOfTheFileDoNotMoveOtherLocations) {
  // The override is elsewhere; the error in the file keeps its file:line:column.
  const std::string yaml = std::string(example_yaml()) + "probe: [1, 2, 3]\n";
  try {
    const Document doc = Document::from_string(yaml, "fluid.yaml", {"time.dt=2e-3"});
    fsi::common::config::read(doc, "fluid", read_example);
    FAIL() << "no Error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "fluid.yaml:14:8: probe must have 2 entries (got 3)");
  }
}

}  // namespace
