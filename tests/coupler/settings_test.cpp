// Shared settings: canonical text, hash, parsing (settings.hpp).
#include "fsi/coupler/settings.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "fsi/common/error.hpp"

namespace fsi::coupler {
namespace {

TEST(SharedSettings, CanonicalTextIsSortedAndExact) {
  SharedSettings a;
  a.set("t_end", 0.1);
  a.set("dt", 2e-5);
  a.set("steps", std::int64_t{5000});
  a.set("scene", std::string("turek-hron-fsi3"));
  EXPECT_EQ(a.canonical_text(), "dt=2e-05\nscene=turek-hron-fsi3\nsteps=5000\nt_end=0.1\n");
  SharedSettings b;  // same values, other insertion order: same hash
  b.set("scene", std::string("turek-hron-fsi3"));
  b.set("steps", 5000);
  b.set("dt", 2e-5);
  b.set("t_end", 0.1);
  EXPECT_EQ(a.hash(), b.hash());
  b.set("dt", std::nextafter(2e-5, 1.0));  // one ulp away: a different setting
  EXPECT_NE(a.hash(), b.hash());
  EXPECT_EQ(parse_canonical_settings(a.canonical_text()), a.entries());
}

TEST(SharedSettings, Fnv1aMatchesTheReferenceValues) {
  // Test vectors of the FNV specification.
  EXPECT_EQ(fnv1a64(""), 0xcbf29ce484222325ULL);
  EXPECT_EQ(fnv1a64("a"), 0xaf63dc4c8601ec8cULL);
  EXPECT_EQ(fnv1a64("foobar"), 0x85944171f73967e8ULL);
}

TEST(SharedSettings, BadKeysAreRefused) {
  SharedSettings s;
  EXPECT_THROW(s.set("", 1.0), common::Error);
  EXPECT_THROW(s.set("a=b", 1.0), common::Error);
  EXPECT_THROW(s.set("a", std::string("x\ny")), common::Error);
}

TEST(TransportKind, NamesRoundTripAndUnknownNamesAreListed) {
  for (const TransportKind k : {TransportKind::mpmd, TransportKind::split, TransportKind::mpi_port,
                                TransportKind::socket}) {
    EXPECT_EQ(parse_transport_kind(transport_kind_name(k)), k);
  }
  try {
    parse_transport_kind("tcp");
    FAIL() << "no error";
  } catch (const common::Error& e) {
    EXPECT_NE(std::string(e.what()).find("expected one of: mpmd, split, mpi-port, socket"),
              std::string::npos);
  }
}

}  // namespace
}  // namespace fsi::coupler
