#!/usr/bin/env bash
# Speed of the solid program (docs/performance.md, section "Solid: Turek-Hron CSM3 and a 3D plate"): time per step and Newton
# iterations per step for Turek-Hron CSM3 (default level, each linear solver) and for the 3D
# leaflet-like plate of ~25,000 tet10 cells (configs/leaflet-plate-3d). Each case is run REPEATS
# times (default 3), niced; the median of time_per_step_s is reported with the command.
#
#   bench/solid/speed.sh [BUILD_DIR] [OUT_DIR] > bench/solid/speed.md 2> bench/solid/speed.log
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=${1:-$root/build}
out=${2:-$root/out/bench-solid-speed}
repeats=${REPEATS:-3}
solid="$build/bin/solid"
mkdir -p "$out"

value() { grep "^$2: " "$1/summary.yaml" | head -1 | sed "s/^$2: //; s/\"//g"; }
median() { sort -g | awk '{ a[NR] = $1 } END { print (NR % 2) ? a[(NR + 1) / 2] : 0.5 * (a[NR / 2] + a[NR / 2 + 1]) }'; }

case_row() {  # case_row NAME SCENE ARGS...
  local name=$1 scene=$2
  shift 2
  local times=()
  for r in $(seq "$repeats"); do
    echo "[speed] $name run $r: solid configs/$scene/solid.yaml $*" >&2
    nice -n 10 "$solid" "$root/configs/$scene/solid.yaml" "$@" --output "$out/$name" --force \
      > "$out/$name.log" 2>&1
    times+=("$(value "$out/$name" time_per_step_s)")
  done
  local t
  t=$(printf '%s\n' "${times[@]}" | median)
  printf '| %s | %s | %s | %s | %.4g s | %s | `solid configs/%s/solid.yaml %s` |\n' "$name" \
    "$(value "$out/$name" elements)" "$(value "$out/$name" unknowns)" "$(value "$out/$name" steps)" \
    "$t" "$(awk -v n="$(value "$out/$name" newton_iterations_per_step)" 'BEGIN { printf "%.2f", n }')" \
    "$scene" "$*"
}

echo "Date: $(date -u +%Y-%m-%d), $(uname -n), $(nproc) cores shared, build $(git -C "$root" rev-parse --short HEAD); median of $repeats runs."
echo
echo "| case | cells | unknowns | steps | time per step | Newton it. per step | command |"
echo "|---|---:|---:|---:|---:|---:|---|"
short="--set time.end_time=1.0 --set output.every=0"
for solver in cholmod umfpack sparse_lu; do
  case_row "csm3_$solver" turek-hron-csm3 $short --set linear_solver=$solver
done
case_row "plate3d_umfpack" leaflet-plate-3d --set time.end_time=1.0e-3 --set output.every=0
