// triad: the machine's sustainable memory bandwidth, as STREAM's triad a[i] = b[i] + s c[i]
// measures it, on every MPI rank at once (one rank per core, as the fluid runs). Each rank owns
// three arrays of N doubles, far larger than the caches; the best of R repetitions counts, and
// the bandwidth is the bytes the kernel must move (read b and c, write a; plus the write-allocate
// read of a that a cache without streaming stores makes: both figures are printed).
//
//   mpirun -np P triad [N = 2^25] [R = 20]
#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  int rank = 0, ranks = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  const std::size_t n = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : (std::size_t{1} << 25);
  const int repetitions = argc > 2 ? std::atoi(argv[2]) : 20;
  std::vector<double> a(n, 0.0), b(n, 1.0), c(n, 2.0);
  const double s = 3.0;
  double best = 1e300;
  for (int r = 0; r < repetitions; ++r) {
    MPI_Barrier(MPI_COMM_WORLD);
    const auto start = std::chrono::steady_clock::now();
    for (std::size_t i = 0; i < n; ++i) a[i] = b[i] + s * c[i];
    const double mine =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    double slowest = 0;  // all ranks stream at once: the pass ends with the slowest
    MPI_Allreduce(&mine, &slowest, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
    best = std::min(best, slowest);
  }
  double check = 0, sum = 0;
  for (std::size_t i = 0; i < n; i += 4096) check += a[i];
  MPI_Reduce(&check, &sum, 1, MPI_DOUBLE, MPI_SUM, 0, MPI_COMM_WORLD);
  if (rank == 0) {
    const double bytes = 3.0 * 8.0 * static_cast<double>(n) * ranks;
    std::printf("ranks %d, %zu doubles per array per rank, best of %d: %.3f ms\n", ranks, n,
                repetitions, best * 1e3);
    std::printf(
        "triad bandwidth: %.2f GB/s (3 arrays), %.2f GB/s counting write-allocate "
        "(check %.0f)\n",
        bytes / best * 1e-9, bytes * 4.0 / 3.0 / best * 1e-9, sum);
  }
  MPI_Finalize();
  return 0;
}
