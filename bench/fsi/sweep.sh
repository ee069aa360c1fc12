#!/usr/bin/env bash
# bench/fsi/sweep.sh [OUT_DIR]
#
# The speed-accuracy trade of the immersed FSI scheme on Turek-Hron FSI3:
# runs the scene from rest to periodic statistics over a sweep of
#   * the fluid mesh size near the flag (solid mesh half of it: the 2:1 rule of
#     Oks et al. 2022, §2.3.2),
#   * the time step (solid coupling.safety: dt = safety * h_min / c_s; the solid sets dt here),
#   * the fluid's Runge-Kutta tableau,
#   * where the solid meets the fluid (solid coupling.points: nodes, the scheme of Oks et al. 2022,
#     or quadrature, degree 6, solid/coupling_points.hpp),
#   * the fluid .geo's other parameters (fluid mesh.parameters, e.g. the far field h_far),
# and writes one CSV row per run (the six tip quantities, their errors against Turek & Hron 2006,
# the largest of the six errors, dt, steps, wall time) into docs/fsi3-speed-accuracy.csv, and a
# PNG of the largest error against wall time into docs/fsi3-speed-accuracy.png (gnuplot).
#
#   bench/fsi/sweep.sh > sweep.log 2>&1 &        # hours on 2 cores: the 5 mm runs dominate
#
# A run whose directory already holds a completed summary.yaml is not repeated (delete it to redo):
# runs are known by name alone, so give a row a new name when you change its settings.
# Environment: FSI_BUILD (default build), FSI_SWEEP (override the list of runs, see below).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=${FSI_BUILD:-$root/build}
out=${1:-$root/out/bench-fsi}
csv=${FSI_CSV:-$root/docs/fsi3-speed-accuracy.csv}
png=${FSI_PNG:-${csv%.csv}.png}
mkdir -p "$out"

# name  fluid_h  solid_h  safety  scheme  [points: nodes (default) | quadrature  [mesh parameters]]
# mesh parameters: fluid.geo's DefineConstants as name=value;name=value ("-" or absent: none).
# Forward Euler is left out: in FSI3 its estimated stable step (1.6e-5 s at 10 mm, 6 m/s: the
# non-dissipative EMAC convection leaves it only the viscous damping) is below the solid's critical
# step. Heun's is above it, so Heun runs at the solid's step with two projections instead of three.
default_runs="h5-s0.8-ssp_rk3 0.005 0.0025 0.8 ssp_rk3
h7.5-s0.8-ssp_rk3 0.0075 0.00375 0.8 ssp_rk3
h10-s0.8-ssp_rk3 0.01 0.005 0.8 ssp_rk3
h10-s0.8-rk4 0.01 0.005 0.8 rk4
h10-s0.8-heun 0.01 0.005 0.8 heun
h10-s0.4-ssp_rk3 0.01 0.005 0.4 ssp_rk3
h5-solid5-s0.8-ssp_rk3 0.005 0.005 0.8 ssp_rk3
h5-q7.5-s0.8-heun 0.005 0.0075 0.8 heun quadrature
h7.5-q11.25-s0.8-heun 0.0075 0.01125 0.8 heun quadrature
h10-q15-s0.8-heun 0.01 0.015 0.8 heun quadrature
h5-q7.5-far10-s0.8-heun 0.005 0.0075 0.8 heun quadrature h_far=0.01"
runs=${FSI_SWEEP:-$default_runs}

value() { awk -v k="$1:" '$1 == k { gsub(/"/, "", $2); print $2 }' "$2"; }
keys=(tip_x_mean tip_x_amplitude tip_x_frequency tip_y_mean tip_y_amplitude tip_y_frequency)

header="name,fluid_h_m,solid_h_m,safety,scheme,dt_s,steps,fluid_nodes,solid_nodes,wall_time_s"
for k in "${keys[@]}"; do header+=",$k,${k}_error"; done
header+=",max_abs_error,date,command,coupling_points,fluid_mesh_parameters"
rows=()
while read -r name fh sh safety scheme points parameters; do
  [ -n "$name" ] || continue
  points=${points:-nodes}
  parameters=${parameters:--}
  dir=$out/$name
  extra=(--set solid.coupling.points="$points")
  [ "$points" = quadrature ] && extra+=(--set solid.coupling.quadrature_degree=6)
  if [ "$parameters" != - ]; then
    IFS=';' read -r -a assignments <<< "$parameters"
    for a in "${assignments[@]}"; do
      if [ -n "$a" ]; then extra+=(--set "fluid.mesh.parameters.$a"); fi
    done
  fi
  cmd="build/bin/fsirun turek-hron-fsi3 --set fluid.mesh.size=$fh --set solid.mesh.size=$sh"
  cmd+=" --set solid.coupling.safety=$safety --set fluid.time.scheme=$scheme ${extra[*]} --no-plot"
  if ! grep -qs "^wall_time_s:" "$dir/summary.yaml"; then
    echo "[sweep] $(date -u +%FT%TZ) $name: $cmd" >&2
    "$build/bin/fsirun" turek-hron-fsi3 --set fluid.mesh.size="$fh" --set solid.mesh.size="$sh" \
      --set solid.coupling.safety="$safety" --set fluid.time.scheme="$scheme" "${extra[@]}" \
      --no-plot --output "$dir" --force > "$dir.log" 2>&1 ||
      { echo "[sweep] $name FAILED, see $dir.log" >&2; continue; }
  fi
  s=$dir/summary.yaml
  row="$name,$fh,$sh,$safety,$scheme,$(value dt "$s"),$(value steps "$s"),$(value nodes "$s"),$(value solid_nodes "$s"),$(value wall_time_s "$s")"
  worst=0
  for k in "${keys[@]}"; do
    e=$(value "${k}_error" "$s")
    row+=",$(value "$k" "$s"),$e"
    worst=$(awk -v a="$worst" -v b="${e:-nan}" 'BEGIN { b = (b < 0) ? -b : b; print (b > a) ? b : a }')
  done
  rows+=("$row,$worst,$(date -u -r "$s" +%F),$cmd,$points,$parameters")  # the date of the run
done <<< "$runs"

{ echo "$header"; printf '%s\n' "${rows[@]}"; } > "$csv"
echo "[sweep] wrote $csv (${#rows[@]} runs)" >&2
if command -v gnuplot > /dev/null && [ ${#rows[@]} -gt 0 ]; then
  gnuplot <<GP
set terminal pngcairo size 900,600 noenhanced
set output "$png"
set datafile separator ","
set logscale xy
set xlabel "wall time [s], 1 fluid + 1 solid rank on 2 cores"
set ylabel "largest relative error of the six tip quantities vs Turek-Hron 2006"
set title "Turek-Hron FSI3, immersed (Oks et al. 2022, Algorithm 1): speed against accuracy"
set grid
plot "$csv" every ::1 using 10:(\$23 > 0 ? \$23 : 1/0):1 with labels point pt 7 offset char 1,0.5 notitle
GP
  echo "[sweep] wrote $png" >&2
fi
