// Progress of a long run: a live bar on a terminal, periodic plain lines in logs.
#include "fsi/common/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>

#include "fsi/common/error.hpp"

namespace fsi::common {
namespace {

double steady_seconds() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

std::string format(const char* pattern, double a, double b = 0.0, double c = 0.0) {
  char text[96];
  std::snprintf(text, sizeof text, pattern, a, b, c);
  return text;
}

constexpr int kBarWidth = 24;

}  // namespace

std::string format_duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0.0)
    return "--";
  if (seconds < 60.0)
    return format("%.1fs", seconds);
  const long long whole = std::llround(seconds);
  char text[48];
  if (whole < 3600) {
    std::snprintf(text, sizeof text, "%lldm%02llds", whole / 60, whole % 60);
  } else {
    std::snprintf(text, sizeof text, "%lldh%02lldm", whole / 3600, (whole % 3600) / 60);
  }
  return text;
}

namespace {

// Under mpirun a rank's stdout is a pseudo-terminal that Open MPI forwards, even when mpirun's own
// output goes to a file: isatty() says yes, and a log file would fill with '\r' redraws. So a
// rank started by mpirun (OMPI_COMM_WORLD_SIZE set; PMI_SIZE for other launchers) prints plain
// lines; a program started directly on a terminal gets the live bar.
bool stdout_is_a_terminal() {
  const bool under_mpirun =
      std::getenv("OMPI_COMM_WORLD_SIZE") != nullptr || std::getenv("PMI_SIZE") != nullptr;
  return !under_mpirun && isatty(fileno(stdout)) == 1;
}

}  // namespace

Progress::Progress(MPI_Comm comm, Options options) : options_(std::move(options)) {
  FSI_ASSERT(options_.t_end > options_.t_start, "Progress needs t_end > t_start (got "
                                                    << options_.t_start << ", " << options_.t_end
                                                    << ")");
  if (!options_.clock)
    options_.clock = steady_seconds;
  if (options_.out == nullptr)
    options_.out = &std::cout;
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  printing_ = rank == 0;
  live_ = options_.live.value_or(stdout_is_a_terminal());
  wall_start_s_ = now();
  last_print_s_ = wall_start_s_;
}

double Progress::now() const {
  return options_.clock();
}

void Progress::update(std::int64_t step, double t) {
  if (!printing_)
    return;
  const double wall = now();
  if (wall - last_print_s_ < (live_ ? options_.redraw_s : options_.interval_s))
    return;
  last_print_s_ = wall;
  emit(status(step, t, false));
}

void Progress::finish(std::int64_t step, double t) {
  if (!printing_)
    return;
  emit(status(step, t, true));
  if (bar_open_) {
    *options_.out << '\n' << std::flush;
    bar_open_ = false;
  }
}

std::string Progress::line(std::int64_t step, double t) const {
  return status(step, t, false);
}

std::string Progress::status(std::int64_t step, double t, bool done) const {
  const double span = options_.t_end - options_.t_start;
  const double fraction = std::clamp((t - options_.t_start) / span, 0.0, 1.0);
  const double elapsed = now() - wall_start_s_;
  const double steps = static_cast<double>(step - options_.step_start);
  std::string text = "[" + options_.label + "] ";
  if (live_) {
    const int filled = static_cast<int>(std::floor(fraction * kBarWidth));
    text += '[';
    text.append(static_cast<std::size_t>(filled), '#');
    text.append(static_cast<std::size_t>(kBarWidth - filled), '.');
    text += "] ";
  }
  text += format("%5.1f%% t = %.6g / %.6g s", 100.0 * fraction, t, options_.t_end);
  text += " | step ";
  text += std::to_string(step);
  text += elapsed > 0.0 ? format(" | %.3g steps/s", steps / elapsed) : " | -- steps/s";
  if (done) {
    text += " | done in " + format_duration(elapsed);
  } else {
    const double eta = fraction > 0.0 ? elapsed * (1.0 - fraction) / fraction : -1.0;
    text += " | elapsed " + format_duration(elapsed) + " | ETA " + format_duration(eta);
  }
  return text;
}

void Progress::emit(const std::string& text) {
  std::ostream& out = *options_.out;
  if (live_) {
    // Blank what a longer previous bar left behind, then return to the line start.
    const std::size_t pad = last_width_ > text.size() ? last_width_ - text.size() : 0;
    out << '\r' << text << std::string(pad, ' ') << std::flush;
    last_width_ = text.size();
    bar_open_ = true;
  } else {
    out << text << '\n' << std::flush;
  }
}

}  // namespace fsi::common
