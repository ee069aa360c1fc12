#pragma once
// Helpers for the checkpoint tests: a per-test directory, a field whose every value has distinct
// bits (special values included), bit-exact comparison.
#include <mpi.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "fsi/common/error.hpp"
#include "fsi/common/mpi_utils.hpp"

namespace fsi::test {

/// <FSI_BINARY_DIR or cwd>/tests/checkpoint_output/np<ranks>/<name>, emptied (rank 0) first. The
/// rank count is in the name so that the np1/np2/np3 runs of ctest -j never share files.
inline std::filesystem::path fresh_checkpoint_dir(const std::string& name) {
  const char* binary = std::getenv("FSI_BINARY_DIR");
  const std::filesystem::path root =
      binary != nullptr ? std::filesystem::path(binary) / "tests" : std::filesystem::current_path();
  const auto dir = root / "checkpoint_output" /
                   ("np" + std::to_string(common::comm_size(MPI_COMM_WORLD))) / name;
  if (common::comm_rank(MPI_COMM_WORLD) == 0) {
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
  }
  MPI_Barrier(MPI_COMM_WORLD);
  return dir;
}

/// Component c of global entry g: irregular bits everywhere, and the values a careless format
/// would change (-0, a subnormal, infinities, a NaN with a payload, the largest double) on the
/// first rows.
inline double field_value(std::int64_t g, int c) {
  switch (g * 8 + c) {
    case 0: return -0.0;
    case 1: return std::numeric_limits<double>::denorm_min();
    case 2: return std::numeric_limits<double>::infinity();
    case 3: return -std::numeric_limits<double>::infinity();
    case 4: return std::bit_cast<double>(std::uint64_t{0x7ff8'0000'dead'beefULL});
    case 5: return std::numeric_limits<double>::max();
    default: break;
  }
  return std::sin(1.0 + 0.7 * static_cast<double>(g) + 0.3 * c) *
         std::pow(10.0, static_cast<double>(g % 7) - 3.0);
}

/// Values beyond 2^53 (not representable as double) and negatives.
inline std::int64_t int_value(std::int64_t g, int c) {
  return (g % 2 == 0 ? 1 : -1) * ((std::int64_t{1} << 60) + 1000 * g + c);
}

/// Values of `components` per entry for the given global indices.
inline std::vector<double> field_for(const std::vector<std::int64_t>& global, int components) {
  std::vector<double> values;
  for (const std::int64_t g : global) {
    for (int c = 0; c < components; ++c) {
      values.push_back(field_value(g, c));
    }
  }
  return values;
}

inline std::vector<std::int64_t> ints_for(const std::vector<std::int64_t>& global, int components) {
  std::vector<std::int64_t> values;
  for (const std::int64_t g : global) {
    for (int c = 0; c < components; ++c) {
      values.push_back(int_value(g, c));
    }
  }
  return values;
}

/// Number of entries whose bits differ (NaN == NaN when the bits agree; -0 != +0).
inline std::int64_t bit_differences(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) {
    return static_cast<std::int64_t>(std::max(a.size(), b.size()));
  }
  std::int64_t differ = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    differ += std::bit_cast<std::uint64_t>(a[i]) != std::bit_cast<std::uint64_t>(b[i]) ? 1 : 0;
  }
  return differ;
}

/// Run `body` and return the fsi::common::Error message it throws ("" when it throws none). Any
/// other exception escapes and fails the test: a user error must never surface as a crash.
template <class Body>
std::string error_of(Body&& body) {
  try {
    body();
  } catch (const common::Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace fsi::test
