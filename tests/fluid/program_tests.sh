#!/usr/bin/env bash
# Program-level tests of the `fluid` executable (registered in tests/fluid/CMakeLists.txt).
#   program_tests.sh unstable   FLUID RANKS   a step far above the limit: exit non-zero with a
#                                             diagnosis, the outputs written so far hold no NaN
#   program_tests.sh regression FLUID RANKS   a shrunk dfg-2d-1 against its stored summary values
# Environment (set by ctest): FSI_SOURCE_DIR, FSI_BINARY_DIR, MPIEXEC and the Open MPI variables.
set -uo pipefail
mode=$1 fluid=$2 ranks=$3
src=${FSI_SOURCE_DIR:?} out=${FSI_BINARY_DIR:?}/tests/fluid-program-$mode-np$ranks
rm -rf "$out"
fail() { echo "FAIL: $*" >&2; exit 1; }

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
  for key in drag_coefficient lift_coefficient pressure_difference kinetic_energy steps nodes; do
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
  echo "PASS"
  ;;
*) fail "unknown mode $mode" ;;
esac
