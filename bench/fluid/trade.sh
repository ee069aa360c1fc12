#!/usr/bin/env bash
# bench/fluid/trade.sh — the fluid's speed-accuracy trade on DFG 2D-1 (steady, Re 20): the error of
# the drag coefficient and of the pressure difference against the reference (John & Matthies
# 2001), and the wall time, across mesh sizes, Runge-Kutta tableaux and the two pressure solvers.
# One rank per run. Prints a Markdown table for docs/performance.md, section "Fluid: DFG 2D-1,
# speed against accuracy".
#   nice -n 10 bench/fluid/trade.sh > trade.md 2> trade.log &      # about 10 minutes on 2 cores
# Environment: FSI_BUILD (default build), FSI_OUT (default $FSI_BUILD/trade).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=${FSI_BUILD:-$root/build}
out=${FSI_OUT:-$build/trade}
mkdir -p "$out"
source "$root/scripts/lib.sh"  # fsi_mpi_env: the Open MPI root/loopback set-up of the tests
fsi_mpi_env

value() { awk -v k="$1:" '$1 == k { gsub(/"/, "", $2); print $2 }' "$2"; }

# mesh size, scheme, pressure solver
# (FSI_TRADE_CASES overrides the list, one case per line.)
default_cases="0.006 ssp_rk3 direct
0.003 ssp_rk3 direct
0.0015 ssp_rk3 direct
0.003 forward_euler direct
0.003 heun direct
0.003 rk4 direct
0.006 ssp_rk3 amg_cg
0.003 ssp_rk3 amg_cg
0.0015 ssp_rk3 amg_cg"
mapfile -t cases <<< "${FSI_TRADE_CASES:-$default_cases}"
echo "| h [m] | scheme | pressure solver | nodes | dt [s] | steps | c_D error | Δp error | wall [s] | µs/step/node | command |"
echo "|---:|---|---|---:|---:|---:|---:|---:|---:|---:|---|"
for c in "${cases[@]}"; do
  read -r h scheme solver <<< "$c"
  dir=$out/h$h-$scheme-$solver
  cmd="build/bin/fluid configs/dfg-2d-1/fluid.yaml --set mesh.size=$h --set time.scheme=$scheme --set pressure_solver.type=$solver"
  echo "[trade] $(date -u +%FT%TZ) $cmd" >&2
  mpirun -np 1 "$build/bin/fluid" "$root/configs/dfg-2d-1/fluid.yaml" --set mesh.size="$h" \
    --set time.scheme="$scheme" --set pressure_solver.type="$solver" --output "$dir" --force \
    > "$dir.log" 2>&1 || { echo "[trade] FAILED: $dir.log" >&2; continue; }
  s=$dir/summary.yaml
  printf '| %s | %s | %s | %s | %.3g | %s | %+.3f %% | %+.3f %% | %.1f | %.3g | `%s` |\n' "$h" "$scheme" \
    "$solver" "$(value nodes "$s")" "$(value dt "$s")" "$(value steps "$s")" \
    "$(awk "BEGIN { print 100 * $(value drag_coefficient_error "$s") }")" \
    "$(awk "BEGIN { print 100 * $(value pressure_difference_error "$s") }")" \
    "$(value wall_time_s "$s")" "$(value us_per_step_per_node "$s")" "$cmd"
done
