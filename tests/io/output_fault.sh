#!/usr/bin/env bash
# A write of the output that fails must end the whole job within seconds, on every rank and in
# the partner program, with the file and the operating system's error; what was written before
# stays. The failure is a file size limit (ulimit -f) set on the fluid's ranks only, with SIGXFSZ
# ignored so that the write returns EFBIG instead of killing the process.
#   output_fault.sh xdmf    BIN_DIR  dfg-2d-1 at 1 cm on 2 ranks, XDMF every 5 steps, 100 KiB:
#                                    fluid.h5 outgrows it (a collective HDF5 write)
#   output_fault.sh qoi     BIN_DIR  a 9-node channel on 2 ranks, a qoi.csv row each step, 8 KiB:
#                                    qoi.csv outgrows it (rank 0 alone writes it)
#   output_fault.sh coupled BIN_DIR  fsi-tiny (1 fluid + 1 solid rank), XDMF each step, 300 KiB
#                                    on the fluid: fluid.h5 outgrows it; the solid must end too
# Environment (set by ctest): FSI_SOURCE_DIR, FSI_BINARY_DIR, MPIEXEC and the Open MPI variables.
set -uo pipefail
case_name=$1 bin=$2
src=${FSI_SOURCE_DIR:?}
work=${FSI_BINARY_DIR:?}/tests/output-fault-$case_name
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
fail() { echo "FAIL ($case_name): $*"; exit 1; }
show() { echo "--- $1"; cat "$1"; }
expect_in() { grep -qF -- "$1" "$2" || { show "$2"; fail "'$1' not in $2"; }; }
# The fluid on $2 ranks under a file size limit of $1 KiB with SIGXFSZ ignored, with the
# fluid's arguments after them, then (after a ':') the rest of an MPMD command line; its output
# in run.log, its status in `code`, at most 120 s.
run_fluid_limited() {
  local kib=$1 ranks=$2
  shift 2
  timeout 120 "$MPIEXEC" --oversubscribe -np "$ranks" \
    bash -c "trap '' XFSZ; ulimit -f $kib; exec \"\$0\" \"\$@\"" "$bin/fluid" "$@" \
    > run.log 2>&1
  code=$?
}

start=$(date +%s)
case $case_name in
xdmf)
  run_fluid_limited 100 2 "$src/configs/dfg-2d-1/fluid.yaml" --set mesh.size=0.01 \
    --set time.end_time=2 --set output.every=5 --output out
  file=out/fluid.h5 message="out/fluid.h5: HDF5 cannot write dataset"
  ;;
qoi)
  run_fluid_limited 8 2 "$src/tests/badinput/cases/fluid_valid.yaml" --set time.end_time=50 \
    --set output.every=0 --set output.qoi_every=1 --output out
  file=out/qoi.csv message="out/qoi.csv: cannot write a row (it is"
  ;;
coupled)
  run_fluid_limited 300 1 "$src/configs/fsi-tiny/fluid.yaml" --set output.every=1 --output out \
    : -np 1 "$bin/solid" "$src/configs/fsi-tiny/solid.yaml" --output out
  file=out/fluid.h5 message="out/fluid.h5: HDF5 cannot write dataset"
  ;;
*) fail "unknown case" ;;
esac
took=$(( $(date +%s) - start ))
echo "exit status $code after $took s"
[ "$code" -ne 124 ] || { show run.log; fail "still running after 120 s"; }
# mpirun's status when a rank leaves with 1 without MPI_Finalize.
[ "$code" -eq 1 ] || { show run.log; fail "exit status $code, expected 1"; }
expect_in "$message" run.log
expect_in "bytes and this process's file size limit is" run.log
! grep -qiE "segmentation fault|signal 11|internal error|bad_alloc" run.log ||
  { show run.log; fail "a crash instead of the error"; }
[ -s "$file" ] || fail "$file is gone: what was written before the failure must stay"
# The rows before the failed one are whole lines (the file is flushed row by row).
[ "$case_name" != qoi ] || [ "$(tail -c 1 "$file" | od -An -c | tr -d ' ')" = '\n' ] ||
  [ "$(wc -l < "$file")" -ge 2 ] || fail "$file holds no complete row"
echo "ok: '$message' and exit 1 after $took s"
