#!/usr/bin/env bash
# The coupling benchmark table of docs/performance.md ("Coupling: one exchange"): every combination of fluid
# mesh size, solid node count and fluid rank count, each run once (medians over its steps).
#   bench/coupling/run.sh [build dir, default build]   (run with nice, in the background: minutes)
set -u
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
bin=${1:-$root/build}/bin/coupling-bench
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_oob_tcp_if_include=lo \
  OMPI_MCA_btl_tcp_if_include=lo OMPI_MCA_btl=self,vader,tcp OMPI_MCA_rmaps_base_oversubscribe=1 \
  OMPI_MCA_hwloc_base_binding_policy=none
echo "| fluid cells | solid nodes | Nf | exchange [ms] | locate | spread | interpolate | recv+send | imbalance | setup [s] |"
echo "|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
for n in ${CELLS_PER_SIDE:-26 56}; do
  for m in ${SOLID_NODES:-1000 10000 100000}; do
    for nf in ${FLUID_RANKS:-1 2 4}; do
      mpirun --oversubscribe -np $((nf + 1)) "$bin" --fluid-ranks "$nf" --cells-per-side "$n" \
        --solid-nodes "$m" --steps "${STEPS:-15}" 2>&1 | grep '^|'
    done
  done
done
