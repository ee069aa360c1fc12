// Protocol messages: round trips, and malformed input named in the error (protocol/messages.hpp,
// transport/wire.hpp).
#include <gtest/gtest.h>

#include "fsi/common/error.hpp"
#include "fsi/coupler/step_control.hpp"
#include "protocol/handshake.hpp"
#include "protocol/messages.hpp"

namespace fsi::coupler::detail {
namespace {

Hello fluid_hello() {
  Hello h;
  h.side = Side::fluid;
  h.dim = 2;
  h.num_ranks = 4;
  h.solid_nodes = -1;
  h.fluid_nodes = 1000;
  h.fluid_cells = 1900;
  SharedSettings s;
  s.set("dt", 1e-5);
  h.settings_hash = s.hash();
  h.settings_text = s.canonical_text();
  h.program = "fluid";
  return h;
}

Hello solid_hello() {
  Hello h = fluid_hello();
  h.side = Side::solid;
  h.num_ranks = 1;
  h.solid_nodes = 42;
  h.fluid_nodes = h.fluid_cells = -1;
  h.program = "solid";
  return h;
}

std::string error_of(const Hello& fluid, const Hello& solid) {
  try {
    check_hellos(fluid, solid);
  } catch (const common::Error& e) {
    return e.what();
  }
  return "";
}

TEST(Protocol, HelloRoundTrip) {
  const Hello h = fluid_hello();
  const Hello back = decode_hello(encode_hello(h));
  EXPECT_EQ(back.side, h.side);
  EXPECT_EQ(back.dim, h.dim);
  EXPECT_EQ(back.num_ranks, h.num_ranks);
  EXPECT_EQ(back.solid_nodes, h.solid_nodes);
  EXPECT_EQ(back.fluid_nodes, h.fluid_nodes);
  EXPECT_EQ(back.fluid_cells, h.fluid_cells);
  EXPECT_EQ(back.settings_hash, h.settings_hash);
  EXPECT_EQ(back.settings_text, h.settings_text);
  EXPECT_EQ(back.program, h.program);
}

TEST(Protocol, HelloLayoutIsTheDocumentedOne) {
  // docs/coupling-protocol.md, "HELLO": 8-byte magic, 4 u32, 3 i64, u64, then two strings.
  const Bytes b = encode_hello(fluid_hello());
  EXPECT_EQ(std::string(reinterpret_cast<const char*>(b.data()), 8), "fsi-cplr");
  const std::size_t fixed = 8 + 4 * 4 + 3 * 8 + 8;
  EXPECT_EQ(b.size(), fixed + 4 + 5 + 4 + fluid_hello().settings_text.size());
  std::uint32_t version = 0;
  std::memcpy(&version, b.data() + 8, 4);
  EXPECT_EQ(version, protocol_version);
}

TEST(Protocol, NotACouplerPeerIsNamed) {
  Bytes junk(64, std::byte{'x'});
  EXPECT_THROW(
      {
        try {
          decode_hello(junk);
        } catch (const common::Error& e) {
          EXPECT_NE(std::string(e.what()).find("not an fsi coupler"), std::string::npos);
          throw;
        }
      },
      common::Error);
}

TEST(Protocol, StepAndVelocityRoundTrip) {
  const std::vector<std::int64_t> ids{3, 9};
  const std::vector<double> x{0.1, 0.2, 0.3, 0.4}, f{1, 2, 3, 4};
  const NodeBlock s = decode_step(encode_step(7, ids, x, f, 0x0f01u), 2, "STEP");
  EXPECT_EQ(s.step, 7);
  EXPECT_EQ(s.control, 0x0f01u);
  EXPECT_EQ(s.ids, ids);
  EXPECT_EQ(s.first, x);
  EXPECT_EQ(s.second, f);
  const NodeBlock v = decode_velocity(encode_velocity(7, ids, x, 0x0200u), 2, "VELOCITY");
  EXPECT_EQ(v.ids, ids);
  EXPECT_EQ(v.control, 0x0200u);
  EXPECT_EQ(v.first, x);
  // Empty blocks are legal: a fluid rank whose box holds none of a solid rank's nodes.
  EXPECT_TRUE(decode_step(encode_step(0, {}, {}, {}), 3, "STEP").ids.empty());
}

TEST(Protocol, TruncatedMessageIsAnError) {
  Bytes b = encode_step(1, std::vector<std::int64_t>{1, 2}, std::vector<double>(4, 0.0),
                        std::vector<double>(4, 0.0));
  b.resize(b.size() - 8);
  try {
    decode_step(b, 2, "STEP from solid rank 1");
    FAIL() << "no error";
  } catch (const common::Error& e) {
    EXPECT_NE(std::string(e.what()).find("STEP from solid rank 1"), std::string::npos) << e.what();
  }
}

TEST(Protocol, AbortAndByeRoundTrip) {
  const Abort a = decode_abort(encode_abort({Side::solid, 3, "Newton failed"}));
  EXPECT_EQ(a.side, Side::solid);
  EXPECT_EQ(a.rank, 3u);
  EXPECT_EQ(a.message, "Newton failed");
  const Bye bye = decode_bye(encode_bye(12, 0x0f01u), "BYE");
  EXPECT_EQ(bye.steps, 12);
  EXPECT_EQ(bye.control, 0x0f01u);
}

TEST(Protocol, StepControlEncodesCheckpointAndSignalAndOrs) {
  const StepControl none{}, checkpoint{true, 0}, term{true, 15}, interrupt{false, 2};
  EXPECT_EQ(none.encode(), 0u);
  EXPECT_EQ(term.encode(), 0x0f01u);
  for (const StepControl& c : {none, checkpoint, term, interrupt})
    EXPECT_EQ(StepControl::decode(c.encode()), c);
  // Either program's checkpoint and either's stop hold for both; two signals: the larger.
  EXPECT_EQ(checkpoint | interrupt, (StepControl{true, 2}));
  EXPECT_EQ(interrupt | term, (StepControl{true, 15}));
  EXPECT_EQ(none | none, none);
}

TEST(Handshake, MatchingHellosPass) {
  EXPECT_EQ(error_of(fluid_hello(), solid_hello()), "");
}

TEST(Handshake, EveryDifferenceIsListedWithBothValues) {
  Hello f = fluid_hello(), s = solid_hello();
  s.dim = 3;
  f.solid_nodes = 40;
  SharedSettings other;
  other.set("dt", 2e-5);
  other.set("t_end", 0.5);
  s.settings_hash = other.hash();
  s.settings_text = other.canonical_text();
  const std::string e = error_of(f, s);
  EXPECT_NE(e.find("between fluid program 'fluid' and solid program 'solid'"), std::string::npos);
  EXPECT_NE(e.find("dimension: fluid 2, solid 3"), std::string::npos) << e;
  EXPECT_NE(e.find("solid node count: fluid expects 40, solid has 42"), std::string::npos) << e;
  EXPECT_NE(e.find("shared setting 'dt': fluid 1e-05, solid 2e-05"), std::string::npos) << e;
  EXPECT_NE(e.find("shared setting 't_end': fluid (not set), solid 0.5"), std::string::npos) << e;
  // Each side holds its own HELLO as built and the other's as decoded from the wire: both must
  // print the same text, so nothing the comparison reads may be lost in the encoding.
  const Hello f_on_the_wire = decode_hello(encode_hello(f));
  const Hello s_on_the_wire = decode_hello(encode_hello(s));
  EXPECT_EQ(error_of(f, s_on_the_wire), e);  // what the fluid prints
  EXPECT_EQ(error_of(f_on_the_wire, s), e);  // what the solid prints
}

TEST(Handshake, VersionAndRoles) {
  Hello f = fluid_hello(), s = solid_hello();
  s.version = protocol_version + 1;
  const std::string expected = "protocol version: fluid " + std::to_string(protocol_version) +
                               ", solid " + std::to_string(protocol_version + 1);
  EXPECT_NE(error_of(f, s).find(expected), std::string::npos) << error_of(f, s);
  s = fluid_hello();
  EXPECT_NE(error_of(f, s).find("both programs are fluid programs"), std::string::npos);
}

}  // namespace
}  // namespace fsi::coupler::detail
