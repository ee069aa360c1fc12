#!/usr/bin/env bash
# bench/fluid/run_validation.sh [SCENE...]
# Runs the fluid validation scenes at three mesh levels each (the last is the scene's default
# resolution) and prints one Markdown table row per run (value, reference, error, dt, nodes, wall
# time, ranks, command, date) from each run's summary.yaml. Long: minutes to an hour per scene on
# 2 cores; run it in the background:
#   nice -n 10 bench/fluid/run_validation.sh > validation.log 2>&1 &
# Environment: FSI_BUILD (default build), FSI_RANKS (default 2), FSI_OUT (default $FSI_BUILD/validation).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=${FSI_BUILD:-$root/build}
ranks=${FSI_RANKS:-2}
out=${FSI_OUT:-$build/validation}
source "$root/scripts/lib.sh"  # fsi_mpi_env: the Open MPI root/loopback set-up of the tests
fsi_mpi_env

# scene -> mesh sizes (coarse to fine; the last one is the scene's default) and summary keys.
declare -A levels=(
  [dfg-2d-1]="0.006 0.003 0.0015"
  [dfg-2d-2]="0.006 0.003 0.0015"
  [turek-hron-cfd3]="0.008 0.004 0.002"
  [turek-hron-cfd2]="0.002"
)
declare -A keys=(
  [dfg-2d-1]="drag_coefficient lift_coefficient pressure_difference"
  [dfg-2d-2]="drag_coefficient_max lift_coefficient_max strouhal"
  [turek-hron-cfd3]="drag_mean drag_amplitude lift_mean lift_amplitude frequency"
  [turek-hron-cfd2]="drag lift"
)
mkdir -p "$out"
scenes=("$@")
[ ${#scenes[@]} -gt 0 ] || scenes=(dfg-2d-1 dfg-2d-2 turek-hron-cfd3 turek-hron-cfd2)

value() { awk -v k="$1:" '$1 == k { gsub(/"/, "", $2); print $2 }' "$2"; }

for scene in "${scenes[@]}"; do
  for h in ${levels[$scene]}; do
    dir=$out/$scene-h$h
    cmd="mpirun -np $ranks build/bin/fluid configs/$scene/fluid.yaml --set mesh.size=$h"
    echo "[validation] $(date -u +%FT%TZ) $cmd" >&2
    mpirun -np "$ranks" "$build/bin/fluid" "$root/configs/$scene/fluid.yaml" \
      --set mesh.size="$h" --output "$dir" --force > "$dir.log" 2>&1 || {
      echo "[validation] $scene h=$h FAILED, see $dir.log" >&2
      continue
    }
    s=$dir/summary.yaml
    for key in ${keys[$scene]}; do
      printf '| %s | %s | %s | %.6g | %.6g | %+.3f %% | %.3g | %s | %.0f | %s | `%s` | %s |\n' \
        "$scene" "$h" "$key" "$(value "$key" "$s")" "$(value "${key}_reference" "$s")" \
        "$(awk "BEGIN { print 100 * $(value "${key}_error" "$s") }")" "$(value dt "$s")" \
        "$(value nodes "$s")" "$(value wall_time_s "$s")" "$(value ranks "$s")" "$cmd" \
        "$(date -u +%F)"
    done
  done
done
