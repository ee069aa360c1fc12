#!/usr/bin/env bash
# run_case.sh NAME PROGRAM RANKS EXIT MESSAGE [ARGS...]
#
# One case of the bad-input catalogue (catalogue.txt): run PROGRAM on RANKS ranks through
# $MPIEXEC with ARGS (fsirun is run as it is: it launches mpirun itself), in a fresh scratch
# directory, and pass when
#   * the exit status is EXIT, and
#   * the combined stdout/stderr contains MESSAGE (a fixed string, not a pattern), and
#   * nothing in it looks like a crash (internal error, sanitizer report, uncaught exception,
#     segmentation fault), unless MESSAGE itself is about one.
# The output is printed in full when the case fails.
set -u
name=$1 program=$2 ranks=$3 expected_exit=$4 message=$5
shift 5
arguments=("$@")
scratch=${FSI_BINARY_DIR:-$PWD}/tests/badinput_output/$name
rm -rf "$scratch" && mkdir -p "$scratch" && cd "$scratch" || exit 2
# timeout: a case that hangs (e.g. one rank waiting in a collective) is a failure, not a stall.
# fsirun launches mpirun itself (the rank counts are then in ARGS: --np-fluid, --np-solid).
if [ "$(basename "$program")" = fsirun ]; then
  timeout --kill-after=10 120 "$program" "$@" >output.txt 2>&1
else
  timeout --kill-after=10 120 "${MPIEXEC:-mpiexec}" -n "$ranks" --oversubscribe "$program" "$@" \
    >output.txt 2>&1
fi
status=$?
fail() {
  echo "badinput case '$name': $1"
  echo "command: $program ${arguments[*]}"
  echo "----- output -----"
  cat output.txt
  exit 1
}
[ "$status" -eq 124 ] && fail "timed out (a hang)"
[ "$status" -eq "$expected_exit" ] || fail "exit status $status, expected $expected_exit"
grep -qF -- "$message" output.txt || fail "the output does not contain: $message"
for crash in "internal error" "AddressSanitizer" "runtime error:" "terminate called" \
             "Segmentation fault" "Aborted" "MPI_ABORT was invoked"; do
  if [[ "$message" != *"$crash"* ]] && grep -qF -- "$crash" output.txt; then
    fail "the output shows a crash ('$crash')"
  fi
done
echo "badinput case '$name': exit $status, message found: $message"
