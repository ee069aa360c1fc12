#pragma once
// Helpers shared by the mesh tests: where the test data is, where to write, error-message checks.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "fsi/common/error.hpp"

namespace fsi::mesh_test {

inline std::filesystem::path env_path(const char* name) {
  const char* value = std::getenv(name);
  return value != nullptr ? std::filesystem::path(value) : std::filesystem::path(".");
}

/// tests/mesh/data in the source tree (FSI_SOURCE_DIR is set by the test harness).
inline std::filesystem::path data_dir() {
  return env_path("FSI_SOURCE_DIR") / "tests/mesh/data";
}

/// Where one test writes, under the build tree (not created).
inline std::filesystem::path output_path(const std::string& name) {
  return env_path("FSI_BINARY_DIR") / "tests/mesh_output" / name;
}

/// A fresh, empty output directory for one test under the build tree.
inline std::filesystem::path output_dir(const std::string& name) {
  const auto dir = output_path(name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// Run f, expect fsi::common::Error, and expect its message to contain every fragment.
inline void expect_error(const std::function<void()>& f,
                         const std::vector<std::string>& fragments) {
  try {
    f();
    ADD_FAILURE() << "expected fsi::common::Error containing '" << fragments.front() << "'";
  } catch (const fsi::common::Error& e) {
    const std::string what = e.what();
    for (const std::string& fragment : fragments) {
      EXPECT_NE(what.find(fragment), std::string::npos)
          << "message '" << what << "' lacks '" << fragment << "'";
    }
  }
}

}  // namespace fsi::mesh_test
