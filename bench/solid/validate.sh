#!/usr/bin/env bash
# Turek-Hron CSM1 and CSM3 validation runs of the solid program: three mesh levels (and two time
# steps for CSM3), niced, one after the other; prints a Markdown table (value, reference, relative
# error, wall time, command) for docs/validation.md, section "Turek-Hron CSM1 and CSM3".
#
#   bench/solid/validate.sh [BUILD_DIR] [OUT_DIR] > bench/solid/validation.md 2> bench/solid/validation.log
#
# Run in the background: the fine CSM3 levels take minutes each on one core.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=${1:-$root/build}
out=${2:-$root/out/bench-solid}
solid="$build/bin/solid"
mkdir -p "$out"

value() { grep "^$2: " "$1/summary.yaml" | head -1 | sed "s/^$2: //; s/\"//g"; }

run() {  # run NAME SCENE ARGS...
  local name=$1 scene=$2
  shift 2
  echo "[validate] $name: solid configs/$scene/solid.yaml $*" >&2
  nice -n 10 "$solid" "$root/configs/$scene/solid.yaml" "$@" --output "$out/$name" --force \
    > "$out/$name.log" 2>&1 || { echo "[validate] $name FAILED (see $out/$name.log)" >&2; return 0; }
}

row() {  # row NAME KEY... : one table row per key
  local name=$1 cmd=$2
  shift 2
  local dir="$out/$name"
  [ -f "$dir/summary.yaml" ] || return 0
  for key in "$@"; do
    printf '| %s | %s | %s | %s | %.3g | %s | %s | `%s` |\n' "$name" "$(value "$dir" elements)" \
      "$key" "$(value "$dir" "$key")" "$(value "$dir" "${key}_reference")" \
      "$(awk -v e="$(value "$dir" "${key}_error")" 'BEGIN { printf "%+.2f %%", 100 * e }')" \
      "$(awk -v w="$(value "$dir" wall_time_s)" 'BEGIN { printf "%.1f s", w }')" "$cmd"
  done
}

csm1_keys=(tip_displacement_x tip_displacement_y)
csm3_keys=(tip_x_mean tip_x_amplitude tip_x_frequency tip_y_mean tip_y_amplitude tip_y_frequency)

for h in 0.01 0.005 0.0025; do run "csm1_h$h" turek-hron-csm1 --set mesh.size=$h; done
for h in 0.01 0.005 0.0025; do run "csm3_h${h}_dt0.005" turek-hron-csm3 --set mesh.size=$h; done
for dt in 0.01 0.0025; do run "csm3_h0.005_dt$dt" turek-hron-csm3 --set time.dt=$dt; done

echo "Date: $(date -u +%Y-%m-%d), $(uname -n), build $(git -C "$root" rev-parse --short HEAD)."
echo
echo "| run | cells | quantity | value | reference | error | wall | command |"
echo "|---|---:|---|---:|---:|---:|---:|---|"
for h in 0.01 0.005 0.0025; do
  row "csm1_h$h" "solid configs/turek-hron-csm1/solid.yaml --set mesh.size=$h" "${csm1_keys[@]}"
done
for h in 0.01 0.005 0.0025; do
  row "csm3_h${h}_dt0.005" "solid configs/turek-hron-csm3/solid.yaml --set mesh.size=$h" \
    "${csm3_keys[@]}"
done
for dt in 0.01 0.0025; do
  row "csm3_h0.005_dt$dt" "solid configs/turek-hron-csm3/solid.yaml --set time.dt=$dt" \
    "${csm3_keys[@]}"
done
