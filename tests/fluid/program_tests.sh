#!/usr/bin/env bash
# Program-level tests of the `fluid` executable (registered in tests/fluid/CMakeLists.txt).
#   program_tests.sh unstable   FLUID RANKS   a step far above the limit: exit non-zero with a
#                                             diagnosis, the outputs written so far hold no NaN
#   program_tests.sh regression FLUID RANKS   a shrunk dfg-2d-1 against its stored summary values
#   program_tests.sh dfg3d      FLUID RANKS   the coarsest dfg-3d-1z level against its stored
#                                             summary values and against the benchmark
# Environment (set by ctest): FSI_SOURCE_DIR, FSI_BINARY_DIR, MPIEXEC and the Open MPI variables.
set -uo pipefail
mode=$1 fluid=$2 ranks=$3
src=${FSI_SOURCE_DIR:?} out=${FSI_BINARY_DIR:?}/tests/fluid-program-$mode-np$ranks
rm -rf "$out"
fail() { echo "FAIL: $*" >&2; exit 1; }

# The keys of summary.yaml in $out against those of the reference file $1.
compare_with() {
  local ref=$1 key got want
  shift
  for key in "$@"; do
    got=$(awk -v k="$key:" '$1 == k { print $2 }' "$out/summary.yaml")
    want=$(awk -v k="$key:" '$1 == k { print $2 }' "$ref")
    [ -n "$got" ] && [ -n "$want" ] || fail "$key missing (got '$got', reference '$want')"
    # Relative 1e-8: rank counts change only the summation order (measured < 1e-12); the margin
    # allows another compiler or BLAS. Same Gmsh version: the mesh itself is deterministic.
    awk -v g="$got" -v w="$want" -v k="$key" 'BEGIN {
      d = g - w; if (d < 0) d = -d; s = w < 0 ? -w : w; if (s == 0) s = 1;
      if (d / s > 1e-8) { printf "FAIL: %s = %s, reference %s\n", k, g, w; exit 1 }
      printf "ok %s = %s (reference %s)\n", k, g, w }' || exit 1
  done
}

case $mode in
unstable)
  # dt = 0.2 s on a coarse DFG 2D-1 mesh whose stable step is about 0.01 s.
  "$MPIEXEC" -n "$ranks" "$fluid" "$src/configs/dfg-2d-1/fluid.yaml" --set mesh.size=0.02 \
    --set time.dt=0.2 --set time.end_time=20 --set output.every=1 --set output.qoi_every=1 \
    --output "$out" > "$out.log" 2>&1
  code=$?
  cat "$out.log"
  [ "$code" -ne 0 ] || fail "exit code 0 for an unstable run"
  grep -q "error: the flow became unstable at step" "$out.log" || fail "no instability diagnosis"
  grep -q "at node [0-9]*, x = (" "$out.log" || fail "the diagnosis does not name the node and position"
  [ -s "$out/qoi.csv" ] || fail "no qoi.csv"
  [ "$(wc -l < "$out/qoi.csv")" -ge 2 ] || fail "qoi.csv holds no good row"
  ! grep -qiE "nan|inf" "$out/qoi.csv" || fail "qoi.csv holds a non-finite value"
  [ -s "$out/fluid.xdmf" ] || fail "no fluid.xdmf of the last good state"
  echo "PASS: exit code $code, $(($(wc -l < "$out/qoi.csv") - 1)) finite qoi rows kept"
  ;;
regression)
  # Reference: tests/fluid/regression/dfg-2d-1-shrunk.yaml (how it was produced is written there).
  ref=$src/tests/fluid/regression/dfg-2d-1-shrunk.yaml
  "$MPIEXEC" -n "$ranks" "$fluid" "$src/configs/dfg-2d-1/fluid.yaml" --set mesh.size=0.02 \
    --set time.end_time=1.0 --output "$out" > "$out.log" 2>&1 || { cat "$out.log"; fail "run failed"; }
  compare_with "$ref" drag_coefficient lift_coefficient pressure_difference kinetic_energy steps \
    nodes
  echo "PASS"
  ;;
dfg3d)
  # Reference: tests/fluid/regression/dfg-3d-1z-coarse.yaml (how it was produced is written there).
  "$MPIEXEC" -n "$ranks" "$fluid" "$src/configs/dfg-3d-1z/fluid.yaml" --set mesh.size=0.02 \
    --output "$out" > "$out.log" 2>&1 || { cat "$out.log"; fail "run failed"; }
  compare_with "$src/tests/fluid/regression/dfg-3d-1z-coarse.yaml" drag_coefficient \
    lift_coefficient pressure_difference kinetic_energy steps nodes
  # Against the benchmark (Braack & Richter 2006, c_D = 6.18533, dp = 0.171007): at this level
  # (h = D/5 on the cylinder) the errors were measured as +9.24 % (c_D) and +2.48 % (dp); the
  # ladder in configs/dfg-3d-1z/README.md shows how they change under refinement. 10 % and 3 %
  # bound them with a margin of about half a percent point; a wrong force normalisation (a length
  # for the area: x 0.41) or a wrong inflow profile falls far outside.
  awk '$1 == "drag_coefficient_error:" { e = $2 < 0 ? -$2 : $2; if (e > 0.10) bad = 1; n++ }
       $1 == "pressure_difference_error:" { e = $2 < 0 ? -$2 : $2; if (e > 0.03) bad = 1; n++ }
       END { if (n != 2 || bad) { print "FAIL: errors against the benchmark out of bounds"; exit 1 }
             print "ok c_D and dp within 10 % and 3 % of Braack & Richter (2006)" }' \
    "$out/summary.yaml" || { grep _error "$out/summary.yaml"; exit 1; }
  echo "PASS"
  ;;
*) fail "unknown mode $mode" ;;
esac
