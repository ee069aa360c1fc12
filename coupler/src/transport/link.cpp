// Error texts shared by the transports (link.hpp).
#include "transport/link.hpp"

#include <sstream>

#include "fsi/common/error.hpp"
#include "transport/wire.hpp"

namespace fsi::coupler::detail {

std::string describe_ranks(Side side, std::span<const int> ranks) {
  std::ostringstream os;
  os << side_name(side) << (ranks.size() == 1 ? " rank " : " ranks ");
  constexpr std::size_t shown = 8;
  for (std::size_t i = 0; i < ranks.size() && i < shown; ++i) os << (i ? ", " : "") << ranks[i];
  if (ranks.size() > shown)
    os << ", ... (" << ranks.size() << " in all)";
  return os.str();
}

void Link::throw_partner_abort(int source, std::span<const std::byte> payload) const {
  std::string reason;
  try {
    reason = decode_abort(payload).message;
  } catch (const common::Error&) {
    reason = "(its ABORT message could not be decoded)";
  }
  std::ostringstream os;
  os << "the " << side_name(remote_side()) << " program stopped the coupling ("
     << side_name(remote_side()) << " rank " << source << "): " << reason;
  throw PartnerStopped(os.str());
}

void Link::throw_timeout(std::span<const int> missing, double timeout,
                         const std::string& what) const {
  FSI_FAIL("timed out after " << timeout << " s waiting for " << what << " from "
                              << describe_ranks(remote_side(), missing) << ": the "
                              << side_name(remote_side())
                              << " program has stopped, hangs, or is slower than the timeout "
                                 "(transport.connect_timeout / exchange_timeout)");
}

}  // namespace fsi::coupler::detail
