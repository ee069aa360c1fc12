// The resolved config (defaults included, reads back the same) and the document-mode reference.
#include <gtest/gtest.h>

#include "example_reader.hpp"
#include "fsi/common/config.hpp"
#include "fsi/common/error.hpp"

namespace {

using fsi::common::config::Block;
using fsi::common::config::Document;
using fsi::common::config::KeyReference;
using fsi::common::config::Schema;
using fsi::test::example_yaml;
using fsi::test::read_example;

std::string resolved_of(const std::string& yaml, const std::vector<std::string>& overrides = {}) {
  const Document doc = Document::from_string(yaml, "fluid.yaml", overrides);
  fsi::common::config::read(doc, "fluid", read_example);
  return doc.resolved_yaml();
}

const Schema kExampleSchema{"fluid", "The example reader.",
                            [](Block& root) { (void)read_example(root); }};

const KeyReference* find(const std::vector<KeyReference>& keys, const std::string& path,
                         const std::string& condition = "") {
  for (const KeyReference& key : keys) {
    if (key.path == path && key.condition == condition)
      return &key;
  }
  return nullptr;
}

TEST(ConfigResolved, HoldsEveryKeyReadWithDefaultsInReadingOrder) {
  EXPECT_EQ(resolved_of(example_yaml(), {"time.dt=2e-3"}),
            "mesh:\n"
            "  file: channel.geo\n"
            "time:\n"
            "  dt: 0.002\n"
            "  t_end: 0.5\n"
            "  every: 10\n"
            "output:\n"
            "  verbose: false\n"
            "  fields: [velocity, pressure]\n"
            "fluid:\n"
            "  density: 1000\n"
            "probe: [0.2, 0.2]\n"
            "boundary_conditions:\n"
            "  - tag: inlet\n"
            "    type: velocity\n"
            "    value: 2\n"
            "    profile: parabolic\n"
            "  - tag: walls\n"
            "    type: wall\n");
}

TEST(ConfigResolved, ReadsBackToTheSameConfig) {
  const std::string once = resolved_of(example_yaml(), {"output.fields=[vorticity]"});
  EXPECT_EQ(resolved_of(once), once);
}

TEST(ConfigResolved, QuotesStringsThatWouldReadAsOtherTypes) {
  const Document doc = Document::from_string(
      "a: \"1\"\nb: \"\"\nc: \"yes\"\nd: \"x: y\"\ne: [\"2.5\", z]\nf: {}\n", "s.yaml");
  Block root = doc.root("s");
  for (const char* key : {"a", "b", "c", "d"}) root.get<std::string>(key).required();
  root.get<std::vector<std::string>>("e").required();
  root.block("f").required();
  root.finish();
  EXPECT_EQ(doc.resolved_yaml(),
            "a: \"1\"\nb: \"\"\nc: \"yes\"\nd: \"x: y\"\ne: [\"2.5\", z]\nf: {}\n");
}

TEST(ConfigResolved, AbsentOptionalValuesAndBlocksAreLeftOut) {
  const Document doc = Document::from_string("a: 1\n", "s.yaml");
  Block root = doc.root("s");
  EXPECT_EQ(root.get<int>("a").optional(), 1);
  EXPECT_FALSE(root.get<double>("b").optional().has_value());
  EXPECT_FALSE(root.block("c").optional().has_value());
  EXPECT_TRUE(root.list("d").or_empty().empty());
  root.finish();
  EXPECT_EQ(doc.resolved_yaml(), "a: 1\nd: []\n");
}

TEST(ConfigReference, RecordsEveryKeyWithTypeDefaultRangeUnitAndDoc) {
  const std::vector<KeyReference> keys = fsi::common::config::collect_reference(kExampleSchema);
  const KeyReference* dt = find(keys, "time.dt");
  ASSERT_NE(dt, nullptr);
  EXPECT_EQ(*dt, (KeyReference{"time.dt", "number", "required", "> 0", "s", "time step", ""}));
  const KeyReference* every = find(keys, "time.every");
  ASSERT_NE(every, nullptr);
  EXPECT_EQ(*every, (KeyReference{"time.every", "integer", "10", ">= 1 and <= 1000", "",
                                  "output interval in steps", ""}));
  const KeyReference* fields = find(keys, "output.fields");
  ASSERT_NE(fields, nullptr);
  EXPECT_EQ(fields->requirement, "[velocity, pressure]");
  EXPECT_EQ(fields->allowed, "each one of: 'velocity', 'pressure', 'vorticity'");
  const KeyReference* probe = find(keys, "probe");
  ASSERT_NE(probe, nullptr);
  EXPECT_EQ(probe->allowed, "2 entries");
  EXPECT_EQ(probe->type, "list of numbers");
}

TEST(ConfigReference, DocumentsNestedBlocksListsAndEveryVariantBranch) {
  const std::vector<KeyReference> keys = fsi::common::config::collect_reference(kExampleSchema);
  ASSERT_NE(find(keys, "time"), nullptr);
  EXPECT_EQ(find(keys, "time")->type, "block");
  EXPECT_EQ(find(keys, "output")->requirement, "optional");
  const KeyReference* list = find(keys, "boundary_conditions");
  ASSERT_NE(list, nullptr);
  EXPECT_EQ(*list, (KeyReference{"boundary_conditions", "list of blocks", "required",
                                 "at least one item", "", "one per boundary tag", ""}));
  const KeyReference* type = find(keys, "boundary_conditions[].type");
  ASSERT_NE(type, nullptr);
  EXPECT_EQ(type->allowed, "one of: 'velocity', 'wall', 'outlet'");
  EXPECT_EQ(type->doc,
            "kind of condition; 'velocity': prescribed inflow; 'wall': no-slip wall; 'outlet': "
            "zero traction");
  const std::string when_velocity = "boundary_conditions[].type = velocity";
  ASSERT_NE(find(keys, "boundary_conditions[].value", when_velocity), nullptr);
  EXPECT_EQ(find(keys, "boundary_conditions[].profile", when_velocity)->requirement, "parabolic");
  EXPECT_EQ(find(keys, "boundary_conditions[].value"), nullptr);  // only under its branch
}

TEST(ConfigReference, NestedVariantsJoinTheirConditionsAndEmptyBranchesAreVisited) {
  int visited = 0;
  const Schema schema{"s", "", [&](Block& root) {
                        root.variant("kind")
                            .branch("a",
                                    [&](Block& b) {
                                      ++visited;
                                      b.variant("shape")
                                          .branch("round",
                                                  [&](Block& c) {
                                                    ++visited;
                                                    c.get<double>("radius").positive().required();
                                                  })
                                          .branch("flat", [&](Block&) { ++visited; })
                                          .or_default("flat");
                                    })
                            .branch("b", [&](Block&) { ++visited; })
                            .required();
                      }};
  const std::vector<KeyReference> keys = fsi::common::config::collect_reference(schema);
  EXPECT_EQ(visited, 4);
  const KeyReference* radius = find(keys, "radius", "kind = a and shape = round");
  ASSERT_NE(radius, nullptr);
  EXPECT_EQ(radius->allowed, "> 0");
  const KeyReference* shape = find(keys, "shape", "kind = a");
  ASSERT_NE(shape, nullptr);
  EXPECT_EQ(shape->requirement, "flat");
}

TEST(ConfigReference, DocumentModeSkipsChecksAndGivesValidPlaceholders) {
  double dt = 0.0;
  int every = 0;
  std::vector<double> center;
  std::string kind;
  const Schema schema{"s", "", [&](Block& root) {
                        dt = root.get<double>("dt").greater_than(0.5).less_than(0.75).required();
                        every = root.get<int>("every").min(3).required();
                        center = root.get<std::vector<double>>("center").size(3).required();
                        kind = root.get<std::string>("kind").one_of({"x", "y"}).required();
                        root.check(false, "dt", "is never checked in document mode");
                        EXPECT_FALSE(root.get<int>("n").optional().has_value());
                        EXPECT_TRUE(root.block("opt").optional().has_value());
                        EXPECT_EQ(root.list("items").or_empty().size(), 1u);
                        EXPECT_TRUE(root.documenting());
                      }};
  EXPECT_NO_THROW(fsi::common::config::collect_reference(schema));
  EXPECT_GT(dt, 0.5);
  EXPECT_LT(dt, 0.75);
  EXPECT_EQ(every, 3);
  EXPECT_EQ(center.size(), 3u);
  EXPECT_EQ(kind, "x");
}

TEST(ConfigReference, MarkdownHasOneTablePerProgram) {
  const Schema other{
      "solid", "", [](Block& root) {
        root.get<std::string>("law").doc("a|b").one_of({"neo_hookean", "svk"}).or_default("svk");
      }};
  const std::string md = fsi::common::config::reference_markdown({kExampleSchema, other});
  EXPECT_EQ(md.rfind("## fluid\n\nThe example reader.\n\n"
                     "| key | type | default | allowed | unit | description |\n"
                     "|---|---|---|---|---|---|\n"
                     "| `mesh` | block | **required** |  |  | the mesh |\n",
                     0),
            0u)
      << md;
  EXPECT_NE(md.find("| `time.dt` | number | **required** | > 0 | s | time step |\n"),
            std::string::npos);
  EXPECT_NE(md.find("| `boundary_conditions[].value` | number | **required** |  | m/s | *when "
                    "`boundary_conditions[].type = velocity`:* peak speed |\n"),
            std::string::npos);
  EXPECT_NE(md.find("## solid\n\n| key |"), std::string::npos);
  EXPECT_NE(md.find("| `law` | string | `svk` | one of: 'neo_hookean', 'svk' |  | a\\|b |"),
            std::string::npos);
}

}  // namespace
