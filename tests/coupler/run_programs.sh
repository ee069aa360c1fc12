#!/usr/bin/env bash
# Program-level coupling tests: the real multi-program set-ups with the fake programs.
#   run_programs.sh <case> <bin dir> <work dir> <data dir>
# Cases: transports, solid-ranks, prescribed, killed-<mpmd|port|socket>, killed-mid-message-mpmd,
#        exits-<port|socket>, aborts-socket, hangs-socket, partner-never-joins-mpmd,
#        no-partner-mpmd, stale-port.
# Needs MPIEXEC and the Open MPI loopback/root environment (set by ctest, fsi_set_mpi_env).
set -u
case_name=$1 bin=$2 work=$3 data=$4
MPIEXEC=${MPIEXEC:-mpirun}
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
started=()  # background processes started here, ended on exit (by pid, never by name)
cleanup() { for p in "${started[@]}"; do kill "$p" 2>/dev/null; done; }
trap cleanup EXIT

fail() { echo "FAIL ($case_name): $*"; exit 1; }
show() { for f in "$@"; do echo "--- $f"; cat "$f"; done; }
expect_in() { grep -qF -- "$1" "$2" || { show "$2"; fail "'$1' not in $2"; }; }
now() { date +%s.%N; }
elapsed_ok() { awk -v a="$1" -v b="$2" -v lim="$3" 'BEGIN { exit !(b - a < lim) }'; }

server_uri=""
start_name_server() {  # Open MPI's name server: needed by two separately started jobs (ports)
  ompi-server --no-daemonize -r "$work/ompi-server.uri" &
  started+=($!)
  for _ in $(seq 100); do [ -s "$work/ompi-server.uri" ] && break; sleep 0.05; done
  [ -s "$work/ompi-server.uri" ] || fail "ompi-server did not start"
  server_uri="--ompi-server file:$work/ompi-server.uri"
}

FLUID="$bin/fakefluid"
SOLID="$bin/fakesolid"
T="--connect-timeout 30 --exchange-timeout 30"

# Run fluid (background) and solid (foreground) as two jobs; $1 transport, $2 extra fluid args,
# $3 solid command line. Sets fluid_rc, solid_rc, solid_end, fluid_end.
two_jobs() {
  local transport=$1 fluid_args=$2 solid_cmd=$3 mpi_extra=""
  [ "$transport" = mpi-port ] && mpi_extra=$server_uri
  ( "$MPIEXEC" --oversubscribe $mpi_extra -np 2 "$FLUID" --transport "$transport" \
      --address-file "$work/address" $T $fluid_args > fluid.log 2>&1; echo $? > fluid.rc; now > fluid.end ) &
  local fluid_job=$!
  started+=($fluid_job)
  eval "$solid_cmd" > solid.log 2>&1
  solid_rc=$?
  solid_end=$(now)
  wait $fluid_job
  fluid_rc=$(cat fluid.rc)
  fluid_end=$(cat fluid.end)
}

case $case_name in
transports)
  # The same scene over MPMD, MPI port, TCP and TCP with the MPI-free solid: identical bytes.
  "$MPIEXEC" --oversubscribe -np 2 "$FLUID" --transport mpmd --out fluid-mpmd.txt \
    : -np 1 "$SOLID" --transport mpmd --out solid-mpmd.txt > mpmd.log 2>&1 || { show mpmd.log; fail "mpmd run"; }
  expect_in "max |u~ - u_exact| = " mpmd.log
  start_name_server
  two_jobs mpi-port "--out fluid-port.txt" \
    "\"$MPIEXEC\" --oversubscribe $server_uri -np 1 \"$SOLID\" --transport mpi-port --address-file \"$work/address\" $T --out solid-port.txt"
  [ "$fluid_rc" = 0 ] && [ "$solid_rc" = 0 ] || { show fluid.log solid.log; fail "port run"; }
  two_jobs socket "--out fluid-socket.txt" \
    "\"$MPIEXEC\" --oversubscribe -np 1 \"$SOLID\" --transport socket --address-file \"$work/address\" $T --out solid-socket.txt"
  [ "$fluid_rc" = 0 ] && [ "$solid_rc" = 0 ] || { show fluid.log solid.log; fail "socket run"; }
  two_jobs socket "--out fluid-nompi.txt" \
    "\"$bin/nompi-solid\" --address-file \"$work/address\" --timeout 30 --out solid-nompi.txt"
  [ "$fluid_rc" = 0 ] && [ "$solid_rc" = 0 ] || { show fluid.log solid.log; fail "nompi run"; }
  for t in port socket nompi; do
    cmp fluid-mpmd.txt fluid-$t.txt || fail "fluid output of $t differs from mpmd"
    cmp solid-mpmd.txt solid-$t.txt || fail "solid output of $t differs from mpmd"
  done
  [ "$(wc -l < solid-mpmd.txt)" = 5 ] || fail "expected 5 steps in solid-mpmd.txt"
  ;;
solid-ranks)
  # One and two solid ranks, one and three fluid ranks: the interpolated velocities are the same
  # bytes (interpolation does not depend on the partitions).
  "$MPIEXEC" --oversubscribe -np 1 "$FLUID" --transport mpmd : -np 1 "$SOLID" --transport mpmd \
    --out a.txt > a.log 2>&1 || { show a.log; fail "1+1 run"; }
  "$MPIEXEC" --oversubscribe -np 3 "$FLUID" --transport mpmd : -np 2 "$SOLID" --transport mpmd \
    --out b.txt > b.log 2>&1 || { show b.log; fail "3+2 run"; }
  expect_in "on 2 solid ranks" b.log
  cmp a.txt b.txt || fail "velocities differ between 1+1 and 3+2 ranks"
  ;;
prescribed)
  # A second solid program written only against the public header: MPMD, then MPI port.
  sed -e "s|@KIND@|mpmd|" -e "s|@ADDRESS@||" "$data/prescribed_rotation.yaml.in" > mpmd.yaml
  "$MPIEXEC" --oversubscribe -np 2 "$FLUID" --transport mpmd --out fluid-mpmd.txt \
    : -np 1 "$bin/solid-prescribed" mpmd.yaml > mpmd.log 2>&1 || { show mpmd.log; fail "mpmd run"; }
  expect_in "solid-prescribed: 5 steps, 64 nodes" mpmd.log
  # Total spread force = the prescribed total force (0, -1) at every step.
  awk '{ if ($4 + 0 > 1e-14 || $4 + 0 < -1e-14 || $5 + 1 > 1e-14 || $5 + 1 < -1e-14) bad = 1 }
       END { exit bad }' fluid-mpmd.txt || { show fluid-mpmd.txt; fail "total force is not (0, -1)"; }
  start_name_server
  sed -e "s|@KIND@|mpi-port|" -e "s|@ADDRESS@|$work/address|" "$data/prescribed_rotation.yaml.in" > port.yaml
  two_jobs mpi-port "--out fluid-port.txt" \
    "\"$MPIEXEC\" --oversubscribe $server_uri -np 2 \"$bin/solid-prescribed\" port.yaml"
  [ "$fluid_rc" = 0 ] && [ "$solid_rc" = 0 ] || { show fluid.log solid.log; fail "port run"; }
  cmp fluid-mpmd.txt fluid-port.txt || fail "port and mpmd runs differ"
  # Its scene is read by the config layer: a bad value is named by file:line:column and key path.
  sed -e "s|@KIND@|mpmd|" -e "s|@ADDRESS@||" -e "s|^  A: .*|  A: [0.5, -1.25, 2.0]|" \
    "$data/prescribed_rotation.yaml.in" > bad.yaml
  "$bin/solid-prescribed" bad.yaml > bad.log 2>&1 && { show bad.log; fail "a 3-entry A was accepted"; }
  expect_in "bad.yaml:13:6: expect_linear_velocity.A must have 4 entries (got 3)" bad.log
  ;;
killed-mpmd|exits-mpmd)
  how=${case_name%%-*}; how=${how/killed/kill}; how=${how/exits/exit}
  begin=$(now)
  "$MPIEXEC" --oversubscribe -np 2 "$FLUID" --transport mpmd $T : -np 1 "$SOLID" --transport mpmd \
    --die-at-step 2 --die-how "$how" > run.log 2>&1
  rc=$?
  [ "$rc" != 0 ] || { show run.log; fail "the job succeeded although the solid died"; }
  elapsed_ok "$begin" "$(now)" 10 || fail "the job took more than 10 s to end"
  expect_in "fakesolid: stopping before step 2" run.log
  grep -qE "exited on signal 9|exited with non-zero status|non-zero exit code" run.log || { show run.log; fail "no message from mpirun"; }
  ;;
killed-port|exits-port|killed-socket|exits-socket)
  how=${case_name%%-*}; how=${how/killed/kill}; how=${how/exits/exit}
  transport=${case_name#*-}; [ "$transport" = port ] && transport=mpi-port && start_name_server
  extra=""; [ "$transport" = mpi-port ] && extra=$server_uri
  two_jobs "$transport" "" \
    "\"$MPIEXEC\" --oversubscribe $extra -np 1 \"$SOLID\" --transport $transport --address-file \"$work/address\" $T --die-at-step 2 --die-how $how"
  [ "$fluid_rc" != 0 ] || { show fluid.log; fail "the fluid exited 0 although the solid died"; }
  elapsed_ok "$solid_end" "$fluid_end" 10 || { show fluid.log; fail "the fluid took more than 10 s after the solid died"; }
  grep -qE "fakefluid: error: the solid program('s rank 0 \(pid [0-9]+ on .*\) has ended| closed the connection)" fluid.log \
    || { show fluid.log; fail "the fluid does not say that the solid went away"; }
  ;;
aborts-socket)
  two_jobs socket "" \
    "\"$MPIEXEC\" --oversubscribe -np 1 \"$SOLID\" --transport socket --address-file \"$work/address\" $T --die-at-step 2 --die-how abort"
  [ "$fluid_rc" != 0 ] && [ "$solid_rc" != 0 ] || { show fluid.log solid.log; fail "exit codes"; }
  expect_in "fakefluid: error: the solid program stopped the coupling (solid rank 0): fakesolid: stopping before step 2 as asked" fluid.log
  ;;
hangs-socket)
  # A solid that stops answering: the fluid's exchange timeout (3 s) ends it with a message.
  ( "$MPIEXEC" --oversubscribe -np 1 "$SOLID" --transport socket --address-file "$work/address" \
      --die-at-step 2 --die-how hang > solid.log 2>&1 ) &
  started+=($!)
  begin=$(now)
  "$MPIEXEC" --oversubscribe -np 2 "$FLUID" --transport socket --address-file "$work/address" \
    --connect-timeout 30 --exchange-timeout 3 > fluid.log 2>&1
  rc=$?
  [ "$rc" != 0 ] || fail "the fluid exited 0 although the solid hangs"
  elapsed_ok "$begin" "$(now)" 20 || fail "the fluid took too long"
  expect_in "fakefluid: error: timed out after 3 s waiting for the positions and forces of step 2 from solid rank 0" fluid.log
  ;;
killed-mid-message-mpmd)
  # The solid sends step 2 (positions and forces of 3000 nodes: above the shared-memory eager
  # size) and is killed before the fluid, asleep, has matched that message; the fluid then reads
  # the payload from a dead process. A blocking receive never returned there (Open MPI 4.1 prints
  # "Read -1, expected ..., errno = 3" and hangs; seen on CI in fsi_kill_fluid_patient_mpirun).
  # mpirun is made patient (odls_base_sigkill_timeout, as docs/operations.md recommends), so only
  # the fluid's own watch of the solid's process can end it within 10 s.
  export OMPI_MCA_odls_base_sigkill_timeout=15
  "$MPIEXEC" --oversubscribe -np 2 "$FLUID" --transport mpmd $T --pause-before-step 2 \
    --out "$work/mid.txt" : -np 1 "$SOLID" --transport mpmd --nodes 3000 --steps 4 \
    --die-at-step 2 --die-how kill-after-send > run.log 2>&1 &
  job=$!
  started+=($job)
  fluid_pattern="^$FLUID .*--out $work/mid.txt" solid_pattern="^$SOLID .*--die-how kill-after-send"
  seen=0  # the clock starts when the solid, once seen running, has gone
  for _ in $(seq 600); do
    if pgrep -f "$solid_pattern" > /dev/null; then seen=1; elif [ $seen = 1 ]; then break; fi
    sleep 0.05
  done
  [ $seen = 1 ] || { kill -KILL "$job"; show run.log; fail "the solid was never seen running"; }
  begin=$(now)
  while pgrep -f "$fluid_pattern" > /dev/null; do
    elapsed_ok "$begin" "$(now)" 10 || { kill -KILL "$job"; show run.log; fail "the fluid still runs 10 s after the solid was killed"; }
    sleep 0.1
  done
  took=$(awk -v a="$begin" -v b="$(now)" 'BEGIN { printf "%.1f", b - a }')
  wait "$job" && fail "exit code 0 although the solid was killed"
  expect_in "fakesolid: stopping before step 2 (--die-how kill-after-send)" run.log
  grep -qE "fakefluid: error: the solid program's rank 0 \(pid [0-9]+ on .*\) has ended while the fluid waited for" run.log ||
    { show run.log; fail "the fluid does not name the killed solid"; }
  echo "the fluid ended $took s after the solid was gone"
  ;;
partner-never-joins-mpmd)
  # The other program of the MPMD job never joins the coupling: the fluid stops at its connect
  # timeout instead of waiting forever.
  # Asserted: the fluid names the problem and calls MPI_Abort within 15 s, and every fluid process
  # has exited within 60 s of it. Not asserted: how fast mpirun itself then ends. In 1 of 3
  # full-suite runs on a loaded 2-core machine (2026-12-17) Open MPI 4.1 had not ended the job
  # 120 s after the abort (the solid had already finalized normally, the fluid processes were
  # gone); alone the case ends in 3 s. So a lingering mpirun whose programs have all exited is
  # killed with a note, and a fluid process still alive is a failure.
  begin=$(now)
  "$MPIEXEC" --oversubscribe -np 2 "$FLUID" --transport mpmd --connect-timeout 2 \
    : -np 1 "$SOLID" --transport mpmd --no-coupling 1 > run.log 2>&1 &
  job=$!
  message="transport mpmd: not every rank of this MPI job joined the coupling within 2 s"
  until grep -qF -- "$message" run.log && grep -qF "MPI_ABORT was invoked" run.log; do
    elapsed_ok "$begin" "$(now)" 15 || { kill -KILL "$job"; show run.log; fail "no error within 15 s"; }
    kill -0 "$job" 2> /dev/null || break
    sleep 0.2
  done
  expect_in "$message" run.log
  for _ in $(seq 300); do kill -0 "$job" 2> /dev/null || break; sleep 0.2; done
  if kill -0 "$job" 2> /dev/null; then
    # mpirun starts the programs of a one-host job as its own children.
    alive=$(pgrep -P "$job" -f "$FLUID" | tr '\n' ' ' || true)
    if [ -n "$alive" ]; then
      kill -KILL $alive "$job" 2> /dev/null || true
      show run.log
      fail "fluid process(es) $alive still running 60 s after the abort"
    fi
    kill -KILL "$job"
    echo "note ($case_name): the fluid processes had exited; mpirun had not ended 60 s later (killed)"
  else
    wait "$job" && fail "exit code 0"
  fi
  ;;
no-partner-mpmd)
  "$MPIEXEC" --oversubscribe -np 2 "$FLUID" --transport mpmd > run.log 2>&1 && fail "exit code 0 without a partner"
  expect_in "this MPI job runs only one program" run.log
  expect_in "mpirun -np Nf fluid fluid.yaml : -np Ns solid solid.yaml" run.log
  ;;
stale-port)
  printf 'fsi-coupler-address 1\ntransport mpi-port\nport_name x\npid 99999999\nhostname %s\nwritten 0\n' \
    "$(hostname)" > "$work/address"
  "$MPIEXEC" --oversubscribe -np 1 "$SOLID" --transport mpi-port --address-file "$work/address" \
    --connect-timeout 2 > run.log 2>&1 && fail "exit code 0 with a stale address file"
  expect_in "the coupling address file is stale (pid 99999999 on host" run.log
  ;;
*)
  fail "unknown case"
  ;;
esac
echo "PASS ($case_name)"
