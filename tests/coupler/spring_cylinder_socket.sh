#!/usr/bin/env bash
# The scene configs/spring-cylinder-socket, shrunk: the fluid program and the outside solid
# spring-body (coupler/tools/spring_body.cpp) as two programs over the TCP transport, launched as
# its README says. Two runs, springs of stiffness k and 2k, 300 steps each on a 430-node mesh.
#   spring_cylinder_socket.sh <bin dir> <scene dir> <work dir>
# Asserted:
#  1. the drag and lift in the fluid's qoi.csv are the body's -sum f (solid-qoi.csv flag_drag,
#     flag_lift), read back by the fluid, to round-off: the file format and the force's sign of
#     docs/coupling-protocol.md are what the fluid reads;
#  2. the springs hold the body: its drag does not depend on k, and its points' largest offset
#     from their anchors halves when k doubles (offset = load / k), both within delta / h.
# Needs MPIEXEC and the Open MPI loopback/root environment (set by ctest, fsi_set_mpi_env).
set -u
bin=$1 scene=$2 work=$3
MPIEXEC=${MPIEXEC:-mpirun}
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
started=()  # background processes started here, ended on exit (by pid, never by name)
cleanup() { for p in "${started[@]}"; do kill "$p" 2>/dev/null; done; }
trap cleanup EXIT
fail() { echo "FAIL: $*"; exit 1; }
show() { for f in "$@"; do echo "--- $f"; cat "$f"; done; }

h=0.02 points=16 end_time=3 dt=0.01  # 16 points 2 pi 0.05 / 16 = 0.0196 m apart: one per cell

# The README's two commands, with a coarse mesh and a short run; $1 stiffness, $2 run directory.
run_scene() {
  local k=$1 out=$2
  ( "$MPIEXEC" --oversubscribe -np 1 "$bin/fluid" "$scene/fluid.yaml" --set mesh.size=$h \
      --set time.end_time=$end_time --set coupling.transport.address_file="$work/address" \
      --set coupling.transport.connect_timeout=30 --output "$out" > "$out.fluid.log" 2>&1
    echo $? > "$out.fluid.rc" ) &
  local fluid_job=$!
  started+=($fluid_job)
  "$bin/spring-body" --address-file "$work/address" --dt $dt --end-time $end_time \
    --fluid-density 1 --points $points --stiffness "$k" --output "$out" --qoi-every 10 \
    --timeout 30 > "$out.body.log" 2>&1
  local body_rc=$?
  wait $fluid_job
  [ "$body_rc" = 0 ] && [ "$(cat "$out.fluid.rc")" = 0 ] ||
    { show "$out.fluid.log" "$out.body.log"; fail "the run with k = $k failed"; }
  grep -qF "spring-body: 300 steps, 16 points, 1 fluid ranks" "$out.body.log" ||
    { show "$out.body.log"; fail "spring-body did not take 300 steps"; }
}

# Column `name` of the last row of a CSV with a header.
last_value() {
  awk -F, -v name="$2" 'NR == 1 { for (i = 1; i <= NF; ++i) if ($i == name) c = i; next }
                        { v = $c } END { printf "%.17g", v }' "$1"
}

run_scene 4 "$work/k4"
run_scene 8 "$work/k8"

# 1. Every qoi.csv row of the fluid against the body's row of the same time. The values travel as
#    shortest round-trip text (exact); the fluid resamples the body's series at its own times,
#    which differ from the body's n dt by the round-off of 300 additions (< 1e-13 s), so the
#    values agree to round-off: 1e-12 of the largest drag.
awk -F, 'FNR == 1 { for (i = 1; i <= NF; ++i) col[FILENAME, $i] = i; next }
         FILENAME ~ /solid-qoi/ { t[++n] = $col[FILENAME, "time"]
                                  d[n] = $col[FILENAME, "flag_drag"]
                                  l[n] = $col[FILENAME, "flag_lift"]
                                  if (d[n] > dmax) dmax = d[n]; next }
         { tf = $col[FILENAME, "time"]; df = $col[FILENAME, "drag"]; lf = $col[FILENAME, "lift"]
           for (j = 1; j <= n; ++j) if (t[j] - tf < 1e-9 && tf - t[j] < 1e-9) break
           if (j > n) { print "no body row at t = " tf; bad = 1; next }
           e = df - d[j]; if (e < 0) e = -e; if (e > err) err = e
           e = lf - l[j]; if (e < 0) e = -e; if (e > err) err = e
           ++rows }
         END { printf "fluid qoi.csv vs body solid-qoi.csv: %d rows, largest difference %.3g N/m " \
                      "(largest drag %.6g N/m)\n", rows, err, dmax
               exit bad || rows != 31 || dmax <= 0 || err > 1e-12 * dmax }' \
  "$work/k4/solid-qoi.csv" "$work/k4/qoi.csv" ||
  { show "$work/k4/qoi.csv" "$work/k4/solid-qoi.csv"; fail "the fluid's drag is not the body's -sum f"; }

# 2. Held: the load is set by the flow around the anchors, so the offsets are load / k. The
#    points' offsets (at most delta) change the interpolation and spreading weights by at most
#    delta / h relative to the held positions, and with them the load: tolerance delta / h.
d4=$(last_value "$work/k4/solid-qoi.csv" flag_drag) d8=$(last_value "$work/k8/solid-qoi.csv" flag_drag)
o4=$(last_value "$work/k4/solid-qoi.csv" max_offset) o8=$(last_value "$work/k8/solid-qoi.csv" max_offset)
awk -v d4="$d4" -v d8="$d8" -v o4="$o4" -v o8="$o8" -v h=$h 'BEGIN {
  tol = o4 / h; dd = d8 / d4 - 1; od = 2 * o8 / o4 - 1
  printf "drag k = 4: %.6g N/m (c_D %.4f), k = 8: %.6g N/m; relative change %.3g\n", d4,
         2 * d4 / (0.2 * 0.2 * 0.1), d8, dd
  printf "largest offset k = 4: %.4g m, k = 8: %.4g m; 2 x ratio - 1 = %.3g; tolerance delta/h %.3g\n",
         o4, o8, od, tol
  exit !(d4 > 0 && dd < tol && -dd < tol && od < tol && -od < tol) }' ||
  fail "the body is not held: its drag or its offsets do not follow k as a held body's do"
echo PASS
