// Handshake exchange and comparison (handshake.hpp).
#include "protocol/handshake.hpp"

#include <set>
#include <sstream>

#include "fsi/common/error.hpp"
#include "fsi/common/mpi_utils.hpp"
#include "supervision/collective.hpp"

namespace fsi::coupler::detail {
namespace {

void broadcast_bytes(Bytes& bytes, MPI_Comm comm) {
  auto size = static_cast<long long>(bytes.size());
  MPI_Bcast(&size, 1, MPI_LONG_LONG, 0, comm);
  bytes.resize(static_cast<std::size_t>(size));
  MPI_Bcast(bytes.data(), static_cast<int>(size), MPI_BYTE, 0, comm);
}

std::string count_text(std::int64_t n) {
  return n < 0 ? "any" : std::to_string(n);
}

void list_setting_differences(const Hello& fluid, const Hello& solid, std::ostringstream& os) {
  const auto f = parse_canonical_settings(fluid.settings_text);
  const auto s = parse_canonical_settings(solid.settings_text);
  std::set<std::string> keys;
  for (const auto& [key, value] : f) keys.insert(key);
  for (const auto& [key, value] : s) keys.insert(key);
  bool listed = false;
  for (const std::string& key : keys) {
    const auto fi = f.find(key);
    const auto si = s.find(key);
    const std::string fv = fi == f.end() ? "(not set)" : fi->second;
    const std::string sv = si == s.end() ? "(not set)" : si->second;
    if (fv == sv)
      continue;
    os << "\n  shared setting '" << key << "': fluid " << fv << ", solid " << sv;
    listed = true;
  }
  if (!listed) {
    // Same text, different hash: only possible if one side computes the hash differently.
    os << "\n  shared settings hash: fluid " << std::hex << fluid.settings_hash << ", solid "
       << solid.settings_hash << std::dec << " (the settings texts are equal)";
  }
}

}  // namespace

Hello exchange_hello(MPI_Comm comm, Link& link, const Hello& mine, double timeout) {
  Bytes theirs;
  on_root_collectively(comm, [&] {
    link.send(0, tag_hello, encode_hello(mine));
    std::vector<Message> m = link.receive(std::vector<int>{0}, timeout, "the handshake (HELLO)");
    FSI_CHECK(m[0].tag == tag_hello, "coupling handshake: the " << side_name(link.remote_side())
                                                                << " sent " << tag_name(m[0].tag)
                                                                << " where HELLO was expected");
    theirs = std::move(m[0].payload);
  });
  broadcast_bytes(theirs, comm);
  return decode_hello(theirs);
}

void check_hellos(const Hello& fluid, const Hello& solid) {
  std::ostringstream os;
  os << "coupling handshake between fluid program '" << fluid.program << "' and solid program '"
     << solid.program << "' failed:";
  const std::size_t header = os.str().size();
  if (fluid.version != solid.version) {
    // The rest of a HELLO of another version cannot be read reliably: report the version alone.
    os << "\n  protocol version: fluid " << fluid.version << ", solid " << solid.version;
    FSI_FAIL(os.str());
  }
  if (fluid.side != Side::fluid || solid.side != Side::solid) {
    os << "\n  roles: both programs are " << side_name(fluid.side)
       << " programs (one fluid and one solid are needed)";
    FSI_FAIL(os.str());
  }
  if (fluid.dim != solid.dim) {
    os << "\n  dimension: fluid " << fluid.dim << ", solid " << solid.dim;
  }
  if (solid.solid_nodes <= 0) {
    os << "\n  solid node count: the solid has " << solid.solid_nodes << " nodes (expected > 0)";
  } else if (fluid.solid_nodes >= 0 && fluid.solid_nodes != solid.solid_nodes) {
    os << "\n  solid node count: fluid expects " << count_text(fluid.solid_nodes) << ", solid has "
       << solid.solid_nodes;
  }
  if (fluid.settings_hash != solid.settings_hash)
    list_setting_differences(fluid, solid, os);
  if (os.str().size() != header)
    FSI_FAIL(os.str());
}

}  // namespace fsi::coupler::detail
