#pragma once
// The file through which the fluid publishes where to reach it (an MPI port name, or a TCP host
// and port) and the solid finds it (docs/coupling-protocol.md, "Address file"). Written to a
// temporary name and renamed, so a reader never sees half a file. The writer's pid and host name
// let a reader recognise a stale file left by a run that has ended.
#include <map>
#include <string>

#include "supervision/deadline.hpp"

namespace fsi::coupler::detail {

/// @brief Parsed contents: "key value" per line, first line "fsi-coupler-address 1".
struct AddressFile {
  std::map<std::string, std::string> entries;
  const std::string& at(const std::string& path, const std::string& key) const;
};

/// @brief Write path atomically (temporary file in the same folder, then rename), with the
/// writer's pid, host name and time added to entries.
///
/// An existing file is first checked: when its writer still runs on this host it belongs to another
/// coupled run, which is an error naming the pid; otherwise it is stale and replaced (with a
/// warning in the log).
void publish_address_file(const std::string& path, std::map<std::string, std::string> entries);

/// @brief Wait for a fresh address file at path (written by a process that still runs, or by one on
/// another host) and return it.
///
/// Throws fsi::common::Error when none appears before the deadline; when a stale file was found
/// the error says so, naming its writer's pid, host and time.
AddressFile wait_for_address_file(const std::string& path, const Deadline& deadline);

/// @brief Remove path (and its knock file) if this process wrote it; never throws.
void remove_address_file(const std::string& path) noexcept;

/// @brief mpi_port: the solid's "I am about to connect" file, path + ".knock". The fluid waits for
/// it before entering MPI_Comm_accept, which MPI cannot time out.
std::string knock_path(const std::string& path);
void write_knock_file(const std::string& path);
/// @brief Wait for the knock file; false when the deadline passed first.
bool wait_for_knock_file(const std::string& path, const Deadline& deadline);

}  // namespace fsi::coupler::detail
