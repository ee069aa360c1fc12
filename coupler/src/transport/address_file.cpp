// Address file: publish, wait for, detect stale (address_file.hpp).
#include "transport/address_file.hpp"

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "fsi/common/error.hpp"
#include "fsi/common/log.hpp"

namespace fsi::coupler::detail {
namespace {

constexpr const char* header_line = "fsi-coupler-address 1";

std::string this_host() {
  char name[256] = {};
  gethostname(name, sizeof(name) - 1);
  return name;
}

// Read and parse; false when the file does not exist or is not an address file.
bool read_address_file(const std::string& path, AddressFile& out) {
  std::ifstream in(path);
  if (!in)
    return false;
  std::string line;
  if (!std::getline(in, line) || line != header_line)
    return false;
  out.entries.clear();
  while (std::getline(in, line)) {
    const std::size_t space = line.find(' ');
    if (space == std::string::npos)
      continue;
    out.entries[line.substr(0, space)] = line.substr(space + 1);
  }
  return out.entries.count("pid") && out.entries.count("hostname");
}

// The writer is known to be gone: same host and no such process.
bool writer_is_gone(const AddressFile& file) {
  if (file.entries.at("hostname") != this_host())
    return false;  // cannot tell: trust it
  const long pid = std::stol(file.entries.at("pid"));
  return kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH;
}

std::string describe_writer(const AddressFile& file) {
  std::ostringstream os;
  os << "pid " << file.entries.at("pid") << " on host " << file.entries.at("hostname");
  if (file.entries.count("written"))
    os << ", written " << file.entries.at("written");
  return os.str();
}

std::string now_text() {
  const auto now = std::chrono::system_clock::now();
  return std::to_string(
             std::chrono::duration_cast<std::chrono::seconds>(now.time_since_epoch()).count()) +
         " (unix time)";
}

}  // namespace

const std::string& AddressFile::at(const std::string& path, const std::string& key) const {
  const auto it = entries.find(key);
  FSI_CHECK(it != entries.end(), path << ": address file has no '" << key << "' line");
  return it->second;
}

void publish_address_file(const std::string& path, std::map<std::string, std::string> entries) {
  FSI_CHECK(!path.empty(), "transport.address_file must be set for this transport");
  AddressFile old;
  if (read_address_file(path, old)) {
    FSI_CHECK(writer_is_gone(old) || old.entries.at("pid") == std::to_string(getpid()),
              path << ": address file belongs to a program that is still running ("
                   << describe_writer(old)
                   << "): another coupled run uses the same transport.address_file");
    common::log::warning("replacing stale coupling address file ", path, " (", describe_writer(old),
                         ")");
  }
  entries["pid"] = std::to_string(getpid());
  entries["hostname"] = this_host();
  entries["written"] = now_text();
  std::ostringstream text;
  text << header_line << "\n";
  for (const auto& [key, value] : entries) text << key << " " << value << "\n";

  const std::string temporary = path + ".tmp." + std::to_string(getpid());
  {
    std::ofstream out(temporary, std::ios::trunc);
    FSI_CHECK(out, path << ": cannot write the coupling address file (temporary " << temporary
                        << "): " << std::strerror(errno));
    out << text.str();
    out.flush();
    FSI_CHECK(out, path << ": writing the coupling address file failed");
  }
  std::error_code ec;
  std::filesystem::rename(temporary, path, ec);
  FSI_CHECK(!ec, path << ": cannot rename " << temporary << " to it: " << ec.message());
}

AddressFile wait_for_address_file(const std::string& path, const Deadline& deadline) {
  FSI_CHECK(!path.empty(), "transport.address_file must be set for this transport");
  AddressFile file;
  bool saw_stale = false;
  AddressFile stale;
  for (;;) {
    if (read_address_file(path, file)) {
      if (!writer_is_gone(file))
        return file;
      saw_stale = true;
      stale = file;
    }
    if (deadline.expired())
      break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  FSI_CHECK(!saw_stale, path << ": the coupling address file is stale (" << describe_writer(stale)
                             << ", a process that no longer runs) and the fluid published no "
                                "fresh one within "
                             << deadline.seconds()
                             << " s (transport.connect_timeout): is the fluid running?");
  FSI_FAIL(path << ": no coupling address file appeared within " << deadline.seconds()
                << " s (transport.connect_timeout): start the fluid with the same "
                   "transport.address_file");
}

void remove_address_file(const std::string& path) noexcept {
  AddressFile file;
  if (read_address_file(path, file) && file.entries.at("pid") == std::to_string(getpid())) {
    std::error_code ec;
    std::filesystem::remove(path, ec);
  }
  std::error_code ec;
  std::filesystem::remove(knock_path(path), ec);
}

std::string knock_path(const std::string& path) {
  return path + ".knock";
}

void write_knock_file(const std::string& path) {
  const std::string knock = knock_path(path);
  const std::string temporary = knock + ".tmp." + std::to_string(getpid());
  {
    std::ofstream out(temporary, std::ios::trunc);
    out << "pid " << getpid() << "\nhostname " << this_host() << "\n";
    FSI_CHECK(out, knock << ": cannot write the coupling knock file");
  }
  std::error_code ec;
  std::filesystem::rename(temporary, knock, ec);
  FSI_CHECK(!ec, knock << ": cannot rename " << temporary << " to it: " << ec.message());
}

bool wait_for_knock_file(const std::string& path, const Deadline& deadline) {
  const std::string knock = knock_path(path);
  for (;;) {
    if (std::filesystem::exists(knock))
      return true;
    if (deadline.expired())
      return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

}  // namespace fsi::coupler::detail
