// Address files: atomic publication, stale files, files of a running program (address_file.hpp).
#include "transport/address_file.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "fsi/common/error.hpp"

namespace fsi::coupler::detail {
namespace {

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("fsi_coupler_unit_" + std::to_string(getpid()) + "_" + name))
      .string();
}

std::string host() {
  char name[256] = {};
  gethostname(name, sizeof(name) - 1);
  return name;
}

void write_foreign(const std::string& path, long pid) {
  std::ofstream(path) << "fsi-coupler-address 1\ntransport socket\nhost 127.0.0.1\nport 1\npid "
                      << pid << "\nhostname " << host() << "\nwritten 0\n";
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const common::Error& e) {
    return e.what();
  }
  return "";
}

TEST(AddressFile, PublishedFileIsReadBackAndRemoved) {
  const std::string path = temp_path("roundtrip");
  publish_address_file(path, {{"transport", "socket"}, {"host", "127.0.0.1"}, {"port", "4242"}});
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp." + std::to_string(getpid())));
  const AddressFile f = wait_for_address_file(path, Deadline(1.0));
  EXPECT_EQ(f.at(path, "port"), "4242");
  EXPECT_EQ(f.at(path, "pid"), std::to_string(getpid()));
  remove_address_file(path);
  EXPECT_FALSE(std::filesystem::exists(path));
}

TEST(AddressFile, StaleFileIsReportedToTheReaderAndReplacedByTheWriter) {
  const std::string path = temp_path("stale");
  write_foreign(path, 99999999);  // above any pid_max: no such process
  const std::string e = error_of([&] { wait_for_address_file(path, Deadline(0.2)); });
  EXPECT_NE(e.find("is stale (pid 99999999 on host " + host()), std::string::npos) << e;
  publish_address_file(path, {{"transport", "socket"}});  // the writer replaces it
  EXPECT_EQ(wait_for_address_file(path, Deadline(0.2)).at(path, "pid"), std::to_string(getpid()));
  remove_address_file(path);
}

TEST(AddressFile, FileOfARunningProgramIsNotTakenOver) {
  const std::string path = temp_path("busy");
  write_foreign(path, getppid());  // a process that certainly runs
  const std::string e = error_of([&] { publish_address_file(path, {{"transport", "socket"}}); });
  EXPECT_NE(e.find("belongs to a program that is still running"), std::string::npos) << e;
  std::filesystem::remove(path);
}

TEST(AddressFile, MissingFileIsATimeoutNamingThePath) {
  const std::string path = temp_path("missing");
  const std::string e = error_of([&] { wait_for_address_file(path, Deadline(0.1)); });
  EXPECT_NE(e.find(path + ": no coupling address file appeared within 0.1 s"), std::string::npos)
      << e;
}

TEST(AddressFile, KnockFile) {
  const std::string path = temp_path("knock");
  EXPECT_FALSE(wait_for_knock_file(path, Deadline(0.05)));
  write_knock_file(path);
  EXPECT_TRUE(wait_for_knock_file(path, Deadline(0.05)));
  std::filesystem::remove(knock_path(path));
}

}  // namespace
}  // namespace fsi::coupler::detail
