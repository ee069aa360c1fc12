// Phase timers: nesting, reduction over ranks, the end-of-run table.
#include "fsi/common/timer.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "fsi/common/error.hpp"

namespace fsi::common {
namespace {

double steady_seconds() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

int depth_of(const std::string& path) {
  return static_cast<int>(std::count(path.begin(), path.end(), '/'));
}

std::string leaf_of(const std::string& path) {
  const std::size_t slash = path.rfind('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

// Depth-first order: each phase right after its parent, siblings in first-start order. The sort
// key of "a/b/c" is (order of "a", order of "a/b", order of "a/b/c").
std::vector<std::string> tree_order(const std::vector<std::string>& paths_in_start_order) {
  std::map<std::string, std::size_t> order;
  for (const std::string& path : paths_in_start_order) order.emplace(path, order.size());
  auto key = [&](const std::string& path) {
    std::vector<std::size_t> k;
    for (std::size_t slash = path.find('/'); slash != std::string::npos;
         slash = path.find('/', slash + 1)) {
      const auto it = order.find(path.substr(0, slash));
      k.push_back(it == order.end() ? 0 : it->second);
    }
    k.push_back(order.at(path));
    return k;
  };
  std::vector<std::string> sorted = paths_in_start_order;
  std::sort(sorted.begin(), sorted.end(),
            [&](const std::string& a, const std::string& b) { return key(a) < key(b); });
  return sorted;
}

std::string join_lines(const std::vector<std::string>& lines) {
  std::string text;
  for (const std::string& line : lines) text += line + "\n";
  return text;
}

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// Rank 0 receives every rank's phase list and returns the union: its own phases first, then the
// ones only other ranks have, each rank's in its start order. Broadcast so all ranks agree.
std::vector<std::string> union_over_ranks(MPI_Comm comm, const std::vector<std::string>& local) {
  int rank = 0;
  int size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  const std::string mine = join_lines(local);
  int length = static_cast<int>(mine.size());
  std::vector<int> lengths(static_cast<std::size_t>(size), 0);
  MPI_Gather(&length, 1, MPI_INT, lengths.data(), 1, MPI_INT, 0, comm);
  std::vector<int> offsets(static_cast<std::size_t>(size), 0);
  for (int r = 1; r < size; ++r) offsets[r] = offsets[r - 1] + lengths[r - 1];
  std::string all(rank == 0 ? static_cast<std::size_t>(offsets.back() + lengths.back()) : 0, '\0');
  MPI_Gatherv(mine.data(), length, MPI_CHAR, all.data(), lengths.data(), offsets.data(), MPI_CHAR,
              0, comm);
  std::string merged;
  if (rank == 0) {
    std::vector<std::string> paths;
    for (const std::string& path : split_lines(all)) {
      if (std::find(paths.begin(), paths.end(), path) == paths.end())
        paths.push_back(path);
    }
    merged = join_lines(paths);
  }
  int merged_length = static_cast<int>(merged.size());
  MPI_Bcast(&merged_length, 1, MPI_INT, 0, comm);
  merged.resize(static_cast<std::size_t>(merged_length));
  MPI_Bcast(merged.data(), merged_length, MPI_CHAR, 0, comm);
  return split_lines(merged);
}

}  // namespace

Timers::Timers(Clock clock) : clock_(clock ? std::move(clock) : Clock(steady_seconds)) {
  created_s_ = clock_();
}

void Timers::start(std::string_view name) {
  FSI_ASSERT(!name.empty() && name.find('/') == std::string_view::npos,
             "timer names are non-empty and contain no '/' (got '" << name << "')");
  std::string path =
      running_.empty() ? std::string(name) : running_.back().path + "/" + std::string(name);
  const std::size_t order = phases_.size();
  phases_.try_emplace(path, Phase{0, 0.0, order});
  running_.push_back({std::move(path), clock_()});
}

void Timers::stop() {
  FSI_ASSERT(!running_.empty(), "Timers::stop() without a running phase");
  const double now = clock_();
  Phase& phase = phases_.at(running_.back().path);
  phase.calls += 1;
  phase.total_s += now - running_.back().started_s;
  running_.pop_back();
}

double Timers::wall_s() const {
  return clock_() - created_s_;
}

std::vector<TimerRow> Timers::local_rows() const {
  std::vector<std::string> paths(phases_.size());
  for (const auto& [path, phase] : phases_) paths[phase.order] = path;
  const double wall = wall_s();
  std::vector<TimerRow> rows;
  for (const std::string& path : tree_order(paths)) {
    const Phase& phase = phases_.at(path);
    TimerRow row;
    row.path = path;
    row.depth = depth_of(path);
    row.calls = phase.calls;
    row.total_s = phase.total_s;
    row.mean_s = phase.calls > 0 ? phase.total_s / static_cast<double>(phase.calls) : 0.0;
    row.percent_of_wall = wall > 0.0 ? 100.0 * phase.total_s / wall : 0.0;
    row.imbalance = 1.0;
    rows.push_back(row);
  }
  return rows;
}

std::vector<TimerRow> Timers::rows(MPI_Comm comm) const {
  std::vector<std::string> local(phases_.size());
  for (const auto& [path, phase] : phases_) local[phase.order] = path;
  const std::vector<std::string> paths = tree_order(union_over_ranks(comm, local));

  const std::size_t n = paths.size();
  std::vector<double> total(n, 0.0);
  std::vector<std::int64_t> calls(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    if (auto it = phases_.find(paths[i]); it != phases_.end()) {
      total[i] = it->second.total_s;
      calls[i] = it->second.calls;
    }
  }
  int size = 1;
  MPI_Comm_size(comm, &size);
  std::vector<double> max_total(n, 0.0);
  std::vector<double> sum_total(n, 0.0);
  std::vector<std::int64_t> max_calls(n, 0);
  const int count = static_cast<int>(n);
  MPI_Allreduce(total.data(), max_total.data(), count, MPI_DOUBLE, MPI_MAX, comm);
  MPI_Allreduce(total.data(), sum_total.data(), count, MPI_DOUBLE, MPI_SUM, comm);
  MPI_Allreduce(calls.data(), max_calls.data(), count, MPI_INT64_T, MPI_MAX, comm);
  double wall = wall_s();
  MPI_Allreduce(MPI_IN_PLACE, &wall, 1, MPI_DOUBLE, MPI_MAX, comm);

  std::vector<TimerRow> rows;
  for (std::size_t i = 0; i < n; ++i) {
    TimerRow row;
    row.path = paths[i];
    row.depth = depth_of(paths[i]);
    row.calls = max_calls[i];
    row.total_s = max_total[i];
    row.mean_s = max_calls[i] > 0 ? max_total[i] / static_cast<double>(max_calls[i]) : 0.0;
    row.percent_of_wall = wall > 0.0 ? 100.0 * max_total[i] / wall : 0.0;
    const double mean_over_ranks = sum_total[i] / size;
    row.imbalance = mean_over_ranks > 0.0 ? max_total[i] / mean_over_ranks : 1.0;
    rows.push_back(row);
  }
  return rows;
}

std::string Timers::table(MPI_Comm comm) const {
  const std::vector<TimerRow> reduced = rows(comm);
  double wall = wall_s();
  MPI_Allreduce(MPI_IN_PLACE, &wall, 1, MPI_DOUBLE, MPI_MAX, comm);
  return format_timer_table(reduced, wall);
}

std::string format_timer_table(const std::vector<TimerRow>& rows, double wall_s) {
  std::size_t name_width = 5;  // "phase"
  for (const TimerRow& row : rows) {
    name_width =
        std::max(name_width, 2 * static_cast<std::size_t>(row.depth) + leaf_of(row.path).size());
  }
  auto padded = [&](const std::string& name) {
    return name + std::string(name_width - std::min(name_width, name.size()), ' ');
  };
  std::ostringstream out;
  char numbers[160];
  std::snprintf(numbers, sizeof numbers, " %10s %12s %12s %7s %8s\n", "calls", "total s", "mean s",
                "% wall", "max/avg");
  out << padded("phase") << numbers;
  for (const TimerRow& row : rows) {
    std::snprintf(numbers, sizeof numbers, " %10lld %12.4f %12.4g %7.1f %8.2f\n",
                  static_cast<long long>(row.calls), row.total_s, row.mean_s, row.percent_of_wall,
                  row.imbalance);
    out << padded(std::string(2 * static_cast<std::size_t>(row.depth), ' ') + leaf_of(row.path))
        << numbers;
  }
  std::snprintf(numbers, sizeof numbers,
                "wall time %.4f s (calls and totals: maximum over ranks)\n", wall_s);
  out << numbers;
  return out.str();
}

}  // namespace fsi::common
