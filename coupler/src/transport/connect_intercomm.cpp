// mpmd / split transport: one MPI job holding both programs (connect.hpp).
#include <set>
#include <vector>

#include "fsi/common/error.hpp"
#include "fsi/common/mpi_utils.hpp"
#include "supervision/collective.hpp"
#include "supervision/deadline.hpp"
#include "supervision/process_watch.hpp"
#include "transport/connect.hpp"
#include "transport/mpi_link.hpp"
#include "transport/process_exchange.hpp"

namespace fsi::coupler::detail {
namespace {

// Tag of the MPI_Intercomm_create handshake on world (any value both programs agree on).
constexpr int intercomm_tag = 4711;

int application_number() {
  int* appnum = nullptr;
  int flag = 0;
  MPI_Comm_get_attr(MPI_COMM_WORLD, MPI_APPNUM, &appnum, &flag);
  return flag ? *appnum : 0;
}

// Check that world holds exactly two programs, one fluid and one solid. Every rank sees the same
// gathered data, so every rank reaches the same verdict (no collective check needed).
void check_two_programs(const std::vector<int>& color, const std::vector<int>& side, Side my_side,
                        bool by_appnum) {
  const std::set<int> colors(color.begin(), color.end());
  const char* transport = by_appnum ? "transport mpmd" : "transport split";
  if (colors.size() == 1) {
    if (by_appnum) {
      FSI_FAIL(transport << ": this MPI job runs only one program (the " << side_name(my_side)
                         << ", " << color.size()
                         << " rank(s), MPI_APPNUM 0 everywhere), so it has no partner. Launch both "
                            "in one job: mpirun -np Nf fluid fluid.yaml : -np Ns solid solid.yaml "
                            "- or couple through transport mpi-port or socket");
    }
    FSI_FAIL(transport << ": every rank of this MPI job is a " << side_name(my_side)
                       << " rank, so it has no partner (split needs both sides in one job)");
  }
  FSI_CHECK(colors.size() == 2, transport << ": this MPI job runs " << colors.size()
                                          << " programs (MPI_APPNUM 0.." << colors.size() - 1
                                          << "); the coupler joins exactly two, a fluid and a "
                                             "solid");
  for (const int c : colors) {
    std::set<int> sides;
    for (std::size_t r = 0; r < color.size(); ++r) {
      if (color[r] == c)
        sides.insert(side[r]);
    }
    FSI_CHECK(sides.size() == 1, transport << ": the ranks of program " << c
                                           << " disagree on whether they are fluid or solid");
  }
  const std::set<int> sides(side.begin(), side.end());
  FSI_CHECK(sides.size() == 2, transport << ": both programs of this MPI job are "
                                         << side_name(my_side)
                                         << " programs; the coupler joins a fluid and a solid");
}

}  // namespace

Connection connect_intercomm(MPI_Comm world, Side side, const TransportSettings& transport,
                             bool by_appnum) {
  const int world_size = common::comm_size(world);
  const int my_side = side == Side::fluid ? 0 : 1;
  const int my_color = by_appnum ? application_number() : my_side;
  const int mine[2] = {my_color, my_side};
  std::vector<int> gathered(2 * static_cast<std::size_t>(world_size));
  // Non-blocking, with a deadline: a partner program that never joins (it ended, runs without
  // coupling, or is not a coupled program) must be an error, not a hang.
  MPI_Request request = MPI_REQUEST_NULL;
  MPI_Iallgather(mine, 2, MPI_INT, gathered.data(), 2, MPI_INT, world, &request);
  const Deadline deadline(transport.connect_timeout);
  Backoff backoff;
  for (int done = 0; !done;) {
    MPI_Test(&request, &done, MPI_STATUS_IGNORE);
    if (done)
      break;
    if (deadline.expired()) {
      FSI_FAIL((by_appnum ? "transport mpmd" : "transport split")
               << ": not every rank of this MPI job joined the coupling within "
               << transport.connect_timeout
               << " s (transport.connect_timeout): the other program ended, runs without coupling, "
                  "or is not a coupled program");
    }
    backoff.pause();
  }
  std::vector<int> color(world_size), sides(world_size);
  for (int r = 0; r < world_size; ++r) {
    color[r] = gathered[2 * r];
    sides[r] = gathered[2 * r + 1];
  }
  check_two_programs(color, sides, side, by_appnum);

  Connection c;
  MPI_Comm_split(world, my_color, common::comm_rank(world), &c.comm);
  int remote_leader = -1;  // lowest rank of world in the other program
  for (int r = 0; r < world_size && remote_leader < 0; ++r) {
    if (color[r] != my_color)
      remote_leader = r;
  }
  MPI_Comm intercomm = MPI_COMM_NULL;
  MPI_Intercomm_create(c.comm, 0, world, remote_leader, intercomm_tag, &intercomm);
  auto link = std::make_unique<MpiLink>(intercomm, side);
  // mpirun ends the job when one of its processes dies, but only after odls_base_sigkill_timeout
  // (twice, SIGTERM then SIGKILL), which is worth raising for clean stops through mpirun
  // (docs/operations.md). Watching the partner's processes as for MPI ports lets a waiting rank
  // notice a crashed or killed partner within a second whatever that timeout is.
  link->watch_partner_processes(exchange_processes(c.comm, *link, transport.connect_timeout));
  c.link = std::move(link);
  return c;
}

}  // namespace fsi::coupler::detail
