// The PROCESSES exchange after connecting (process_exchange.hpp).
#include "transport/process_exchange.hpp"

#include "supervision/collective.hpp"
#include "transport/byte_buffer.hpp"
#include "transport/wire.hpp"

namespace fsi::coupler::detail {

std::vector<ProcessId> exchange_processes(MPI_Comm comm, Link& link, double timeout) {
  // Gather "host\0pid" of every local rank on rank 0.
  const ProcessId me = this_process();
  ByteWriter mine;
  mine.put_string(me.host);
  mine.put(static_cast<std::int64_t>(me.pid));
  Bytes entry = mine.take();
  const int size = common::comm_size(comm);
  int length = static_cast<int>(entry.size());
  std::vector<int> lengths(size), offsets(size + 1, 0);
  MPI_Gather(&length, 1, MPI_INT, lengths.data(), 1, MPI_INT, 0, comm);
  for (int r = 0; r < size; ++r) offsets[r + 1] = offsets[r] + lengths[r];
  Bytes table(static_cast<std::size_t>(offsets[size]));
  MPI_Gatherv(entry.data(), length, MPI_BYTE, table.data(), lengths.data(), offsets.data(),
              MPI_BYTE, 0, comm);

  Bytes theirs;
  on_root_collectively(comm, [&] {
    ByteWriter w;
    w.put(static_cast<std::uint32_t>(size));
    w.put_raw(std::string_view(reinterpret_cast<const char*>(table.data()), table.size()));
    link.send(0, tag_processes, w.take());
    auto m = link.receive(std::vector<int>{0}, timeout, "the partner's process list (PROCESSES)");
    FSI_CHECK(m[0].tag == tag_processes,
              "coupling: expected PROCESSES, received "
                  << tag_name(m[0].tag)
                  << (m[0].tag == tag_hello ? " (the partner speaks coupling protocol 2 or older, "
                                              "which sent no PROCESSES on mpmd and split)"
                                            : ""));
    theirs = std::move(m[0].payload);
  });
  long long bytes = static_cast<long long>(theirs.size());
  MPI_Bcast(&bytes, 1, MPI_LONG_LONG, 0, comm);
  theirs.resize(static_cast<std::size_t>(bytes));
  MPI_Bcast(theirs.data(), static_cast<int>(bytes), MPI_BYTE, 0, comm);

  ByteReader r(theirs, "PROCESSES");
  std::vector<ProcessId> processes(r.get<std::uint32_t>());
  for (auto& p : processes) {
    p.host = r.get_string();
    p.pid = static_cast<long>(r.get<std::int64_t>());
  }
  r.expect_end();
  return processes;
}

}  // namespace fsi::coupler::detail
