#pragma once
// The error an agreed stop (SIGINT/SIGTERM, signals.hpp) ends a run with, thrown by RunGuard::stop
// (run_guard.hpp) on every rank. Header-only, beside Error (util): code that only has to recognise
// a stop (the coupler lets it pass without telling the partner, which stops after the same step)
// does not depend on the checkpoint area for it.
#include <string>

#include "fsi/common/error.hpp"

namespace fsi::common {

/// @brief The error a stopped run ends with: main() may exit with exit_code() (128 + signal, the
/// shell's convention) instead of 1.
class RunStopped : public Error {
 public:
  RunStopped(const std::string& what, int signal) : Error(what), signal_(signal) {}
  [[nodiscard]] int signal() const { return signal_; }
  [[nodiscard]] int exit_code() const { return 128 + signal_; }

 private:
  int signal_;
};

}  // namespace fsi::common
