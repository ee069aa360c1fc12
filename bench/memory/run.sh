#!/usr/bin/env bash
# bench/memory/run.sh: the machine's memory bandwidth (STREAM-like triad, triad.cpp) on 1 and 2
# ranks, the ceiling that docs/performance.md holds the fluid's kernels against. Builds with the
# MPI compiler wrapper at -O3 -march=native into build/bench/; takes a few seconds. Run it on
# idle cores: another job's memory traffic lowers the figure.
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
source "$ROOT/scripts/lib.sh"
fsi_mpi_env
mkdir -p "$ROOT/build/bench"
mpicxx -std=c++20 -O3 -march=native -o "$ROOT/build/bench/triad" "$ROOT/bench/memory/triad.cpp"
echo "load average: $(cut -d' ' -f1-3 /proc/loadavg)"
for ranks in 1 2; do
  mpirun -np "$ranks" "$ROOT/build/bench/triad" "$@"
done
