#!/usr/bin/env bash
# Program-level checkpoint/restart tests, registered in tests/restart/CMakeLists.txt.
#   restart_tests.sh fluid RANKS      standalone fluid: run 2K steps with a checkpoint every K; resume
#                                     a second run from step K; the two step-2K checkpoints agree
#   restart_tests.sh solid RANKS      the same for the standalone dynamic solid (Newmark)
#   restart_tests.sh stop RANKS PROGRAM SIGNAL   SIGTERM or SIGINT to one rank of the fluid or
#                                     the solid alone mid-run: exit 143 (130) within 10 s, the
#                                     message names the checkpoint, which resumes the run
#   restart_tests.sh fluid_wall RANKS  the fluid alone checkpointing by wall time only (every
#                                     2 ms): >= 2 complete checkpoints of distinct steps; resumes
#   restart_tests.sh fsi RANKS STEP [RESUME_RANKS]   coupled fsi-tiny on RANKS fluid ranks through
#                                     fsirun: 2 STEP steps uninterrupted, and resumed from the
#                                     checkpoints of STEP (on RESUME_RANKS fluid ranks); both
#                                     programs' last checkpoints agree
#   restart_tests.sh fsi_stop RANKS PROGRAM   SIGTERM to one rank of PROGRAM (fluid or solid), or
#                                     to fsirun itself (launcher), in a coupled run: both programs
#                                     checkpoint the same step, the job exits 143 within 10 s and
#                                     fsirun reports a stop; the pair resumes
#   restart_tests.sh fsi_kill RANKS [PROGRAM [TIMEOUT]]   kill -9 of the solid (or PROGRAM)
#                                     mid-run: the job ends non-zero within 10 s naming the killed
#                                     rank, also when mpirun's odls_base_sigkill_timeout is TIMEOUT
#                                     s; the last pair of checkpoints resumes the run to its end
# Environment (set by ctest): FSI_SOURCE_DIR, FSI_BINARY_DIR, MPIEXEC and the Open MPI variables.
#
# Tolerance: restored states are the stored bits and the runs repeat the same arithmetic, so the
# states agree exactly; the check is h5diff -p 1e-12 (relative): a restart must
# reproduce the state to round-off, and that bound leaves room for nothing else. A wrong restore (a missing field, a step counter off by one, a re-imposed boundary value)
# moves the state by far more.
set -uo pipefail
mode=$1 ranks=$2 extra=${3:-}
tolerance=1e-12
# One directory per case (all arguments in its name), so that cases may run in parallel.
case_name=$(IFS=-; echo "$*")
src=${FSI_SOURCE_DIR:?} bin=${FSI_BINARY_DIR:?}/bin out=${FSI_BINARY_DIR:?}/tests/restart-$case_name
rm -rf "$out"
mkdir -p "$out"
fail() { echo "FAIL: $*" >&2; exit 1; }
run() {  # run LOG PROGRAM ARGS...: the program on $ranks ranks, output to LOG; returns its status
  local log=$1; shift
  "$MPIEXEC" -n "$ranks" --oversubscribe "$@" > "$log" 2>&1
}
same_arrays() {  # same_arrays A.h5 B.h5 ARRAY...: every array agrees to $tolerance relative
  local a=$1 b=$2; shift 2
  [ -f "$a" ] || fail "no checkpoint $a"
  [ -f "$b" ] || fail "no checkpoint $b"
  for name in "$@"; do
    h5diff -p "$tolerance" "$a" "$b" "/arrays/$name" "/arrays/$name" > "$out/h5diff.log" 2>&1 ||
      { cat "$out/h5diff.log"; fail "/arrays/$name differs between $a and $b"; }
    echo "ok /arrays/$name agrees to $tolerance: $(basename "$a")"
  done
}
fsirun() {  # fsirun LOG ARGS...: fsi-tiny (dt 2e-5) on $ranks fluid ranks; returns the job's status
  local log=$1; shift
  "$bin/fsirun" "$src/configs/fsi-tiny" --no-plot --np-fluid "$ranks" --set time.dt=2e-5 "$@" \
    > "$log" 2>&1
}
background() {  # background NAME ARGS...: fsirun into $out/NAME, its status into $out/NAME.status
  local name=$1; shift
  ( fsirun "$out/$name.log" --output "$out/$name" "$@"; echo $? > "$out/$name.status" ) &
}
wait_status() {  # wait_status NAME SECONDS: true when the job ended within SECONDS
  for _ in $(seq $(($2 * 10))); do [ -s "$out/$1.status" ] && return 0; sleep 0.1; done
  return 1
}
pid_of() {  # pid_of PROGRAM NAME: the newest process of PROGRAM writing into $out/NAME
  pgrep -n -f "^$bin/$1 .*--output $out/$2( |\$)"  # ^: not mpiexec, whose arguments are the same
}
seconds() { awk -v n="$1" 'BEGIN { printf "%.17g", n * 2e-5 }'; }  # end time of N fsi-tiny steps
attribute() {  # attribute FILE NAME: a root attribute's value
  h5dump -a "/$2" "$1" | awk '/\(0\)/ { print $2; exit }'
}

fluid_args=("$src/configs/dfg-2d-1/fluid.yaml" --set mesh.size=0.02 --set time.dt=0.01)
solid_args=("$src/configs/turek-hron-csm3/solid.yaml" --set mesh.size=0.02 --set output.every=0)

case $mode in
fluid | solid)
  if [ "$mode" = fluid ]; then
    prog=("$bin/fluid" "${fluid_args[@]}" --set time.end_time=0.4)
    arrays=(velocity kinematic_pressure) k=20 n=40
  else
    prog=("$bin/solid" "${solid_args[@]}" --set time.end_time=0.4 --set time.dt=0.01)
    arrays=(displacement velocity acceleration) k=20 n=40
  fi
  ck=(--set checkpoint.every_steps=$k)
  run "$out/full.log" "${prog[@]}" "${ck[@]}" --output "$out/full" ||
    { cat "$out/full.log"; fail "the uninterrupted run failed"; }
  mid=$(printf '%s/full/checkpoints/%s_%08d.h5' "$out" "$mode" $k)
  run "$out/resumed.log" "${prog[@]}" "${ck[@]}" --restart "$mid" --output "$out/resumed" ||
    { cat "$out/resumed.log"; fail "the resumed run failed"; }
  grep -q "restarted from .*_$(printf %08d $k).h5: step $k" "$out/resumed.log" ||
    { cat "$out/resumed.log"; fail "the resumed run does not say where it resumed"; }
  end=$(printf '%s_%08d.h5' "$mode" $n)
  [ "$(attribute "$out/resumed/checkpoints/$end" step)" = "$n" ] || fail "resumed run's last step"
  same_arrays "$out/full/checkpoints/$end" "$out/resumed/checkpoints/$end" "${arrays[@]}"
  # The control: the state did change between the two checkpoints (a run that restored nothing
  # and stepped nothing would pass the comparison above only if this failed).
  ! h5diff -q "$mid" "$out/full/checkpoints/$end" "/arrays/${arrays[0]}" "/arrays/${arrays[0]}" ||
    fail "the state did not change from step $k to $n"
  echo "PASS"
  ;;
stop)
  # stop RANKS PROGRAM SIGNAL: PROGRAM (fluid or solid) alone, SIGNAL (TERM or INT) to its newest
  # rank; exit 128 + signal within 10 s, a checkpoint of the stop step that resumes the run.
  program=$extra sig=${4:?signal} want=$([ "$4" = INT ] && echo 130 || echo 143)
  if [ "$program" = fluid ]; then
    args=("${fluid_args[@]}")
  else
    args=("${solid_args[@]}" --set time.dt=0.005)  # stable on this mesh well past t = 30 s
  fi
  ( "$MPIEXEC" -n "$ranks" --oversubscribe "$bin/$program" "${args[@]}" --set time.end_time=1e6 \
      --output "$out/run" > "$out/run.log" 2>&1
    echo $? > "$out/run.status" ) &
  # Wait for the time loop (a progress line), then signal the newest process only.
  for _ in $(seq 600); do grep -q "$program.*step" "$out/run.log" 2>/dev/null && break; sleep 0.1; done
  sleep 1
  pid=$(pid_of "$program" run)
  [ -n "$pid" ] || { cat "$out/run.log"; fail "no $program process to signal"; }
  start=$(date +%s.%N)
  kill -"$sig" "$pid"
  wait_status run 10 || { kill -KILL "$pid"; fail "still running 10 s after SIG$sig"; }
  took=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }')
  cat "$out/run.log"
  code=$(cat "$out/run.status")
  [ "$code" -eq "$want" ] || fail "exit status $code after SIG$sig, expected $want"
  grep -q "$program: stopped by SIG$sig after step [0-9]* .*last checkpoint: .*${program}_[0-9]*.h5" \
    "$out/run.log" || fail "no stop message naming the checkpoint"
  ck=$(ls "$out/run/checkpoints/${program}_"*.h5 | tail -1)
  step=$(attribute "$ck" step)
  echo "stopped after step $step in $took s"
  # Resume to 20 steps past the stop: the resumed run starts at the stop's step.
  run "$out/resumed.log" "$bin/$program" "${args[@]}" --set time.end_time=1e6 \
    --set time.max_steps=$((step + 20)) --restart "$out/run" --output "$out/resumed" ||
    { cat "$out/resumed.log"; fail "resume failed"; }
  grep -q "restarted from $ck: step $step" "$out/resumed.log" || fail "did not resume from $ck"
  # The resumed run ends exactly 20 steps past the stop (the fluid counts steps from t = 0 in its
  # summary; the solid's summary says whether its run completed).
  if [ "$program" = fluid ]; then
    grep -q "^steps: $((step + 20))$" "$out/resumed/summary.yaml" ||
      fail "the resumed fluid run did not end at step $((step + 20))"
  else
    grep -qE "^status: \"?completed" "$out/resumed/summary.yaml" ||
      fail "the resumed solid run did not complete"
  fi
  last=$(tail -n 1 "$out/resumed/qoi.csv" | cut -d, -f1)
  echo "PASS: exit $want after $took s, resumed from step $step to t = $last"
  ;;
fluid_wall)
  # Checkpoints by wall time only (checkpoint.every_seconds) on RANKS ranks: the ranks agree on
  # when (the first over the limit decides), so every checkpoint is one complete file. 200 steps
  # take ~30 ms of stepping on one idle core (measured 2026-12-17: 500 in 0.08 s) and up to 15 s
  # on an overloaded one (2 ranks oversubscribed): every 2 ms gives at least two either way (at
  # most one per step). The newest resumes the run.
  run "$out/run.log" "$bin/fluid" "${fluid_args[@]}" --set time.end_time=2 \
    --set checkpoint.every_seconds=0.002 --output "$out/run" ||
    { cat "$out/run.log"; fail "the run failed"; }
  written=$(grep -c "checkpoint: step [0-9]* written" "$out/run.log")
  [ "$written" -ge 2 ] || { cat "$out/run.log"; fail "$written checkpoint(s) by wall time, expected >= 2"; }
  distinct=$(grep -o "checkpoint: step [0-9]*" "$out/run.log" | sort -u | wc -l)
  [ "$distinct" = "$written" ] || fail "two checkpoints hold the same step"
  ls "$out/run/checkpoints/"*.tmp 2> /dev/null && fail "a .tmp file was left"
  newest=$(ls "$out/run/checkpoints/"fluid_*.h5 | tail -n 1)
  step=$(attribute "$newest" step)
  run "$out/resumed.log" "$bin/fluid" "${fluid_args[@]}" --set time.end_time=1e6 \
    --set time.max_steps=$((step + 10)) --restart "$newest" --output "$out/resumed" ||
    { cat "$out/resumed.log"; fail "resume from $newest failed"; }
  grep -q "^steps: $((step + 10))$" "$out/resumed/summary.yaml" || fail "did not resume at $step"
  echo "PASS: $written checkpoints by wall time, resumed from step $step"
  ;;
fsi)
  k=$extra n=$((2 * extra))
  ck=(--set checkpoint.every_steps=$k --set time.end_time=$(seconds $n))
  fsirun "$out/full.log" "${ck[@]}" --output "$out/full" ||
    { cat "$out/full.log"; fail "the uninterrupted run failed"; }
  # A coupled restart names a directory (both programs pick their own file): the pair of STEP.
  mkdir -p "$out/from"
  cp "$(printf '%s/full/checkpoints/fluid_%08d.h5' "$out" $k)" \
    "$(printf '%s/full/checkpoints/solid_%08d.h5' "$out" $k)" "$out/from/" || fail "no pair at $k"
  # A 4th argument resumes on that many fluid ranks: the checkpoint holds global arrays, so any
  # partition reads it. The sums over a node's cells then run in another order, so the states
  # agree to round-off, not bit for bit. Measured 2026-12-17 (1 -> 2 ranks, 20 steps on): absolute
  # differences ~1e-17, pointwise relative up to ~2e-10 on near-zero components; 1e-9 is 5x that
  # and still far below a wrong restore's error (a step off moves the state by ~1e-3 relative).
  resume_ranks=${4:-$ranks}
  [ "$resume_ranks" = "$ranks" ] || tolerance=1e-9
  ranks=$resume_ranks fsirun "$out/resumed.log" "${ck[@]}" --restart "$out/from" --output "$out/resumed" ||
    { cat "$out/resumed.log"; fail "the resumed run failed"; }
  for p in fluid solid; do
    grep -q "\[$p\] restarted from .*${p}_$(printf %08d $k).h5: step $k" "$out/resumed.log" ||
      { cat "$out/resumed.log"; fail "$p does not say it resumed at step $k"; }
  done
  end=$(printf '%08d.h5' $n)
  same_arrays "$out/full/checkpoints/fluid_$end" "$out/resumed/checkpoints/fluid_$end" \
    velocity kinematic_pressure coupling_force
  same_arrays "$out/full/checkpoints/solid_$end" "$out/resumed/checkpoints/solid_$end" \
    displacement velocity extra_inertia_force
  if [ "$resume_ranks" = "$ranks" ]; then
    [ "$(tail -n 1 "$out/full/solid-qoi.csv")" = "$(tail -n 1 "$out/resumed/solid-qoi.csv")" ] ||
      fail "the last tip rows differ"
  else
    paste -d, <(tail -n 1 "$out/full/solid-qoi.csv") <(tail -n 1 "$out/resumed/solid-qoi.csv") |
      awk -F, -v tol="$tolerance" '{ n = NF / 2; for (i = 1; i <= n; ++i) { a = $i; b = $(i + n);
        d = a - b; d = d < 0 ? -d : d; m = a < 0 ? -a : a; if (d > tol * m + 1e-300) exit 1 } }' ||
      fail "the last tip rows differ by more than $tolerance relative"
  fi
  ! h5diff -q "$out/from/solid_$(printf %08d $k).h5" "$out/full/checkpoints/solid_$end" \
    /arrays/displacement /arrays/displacement || fail "the solid did not move from step $k to $n"
  # Checkpoints of two different steps: the handshake refuses them, naming both steps.
  mkdir -p "$out/mixed"
  cp "$out/from/fluid_$(printf %08d $k).h5" "$out/full/checkpoints/solid_$end" "$out/mixed/"
  ! fsirun "$out/mixed.log" "${ck[@]}" --restart "$out/mixed" --output "$out/mixed-run" ||
    fail "a restart from the fluid's step $k and the solid's step $n ran"
  grep -q "shared setting 'restart_step': fluid $k, solid $n" "$out/mixed.log" ||
    { cat "$out/mixed.log"; fail "the mismatch of restart steps is not named"; }
  echo "PASS"
  ;;
fsi_stop)
  background run --set time.end_time=10
  for _ in $(seq 600); do grep -q "solid.*t = " "$out/run.log" 2>/dev/null && break; sleep 0.1; done
  sleep 1
  if [ "$extra" = launcher ]; then  # fsirun itself (a batch system's stop, a user's Ctrl-C)
    pid=$(pgrep -n -f "$bin/fsirun .*--output $out/run( |\$)")
  else
    pid=$(pid_of "$extra" run)
  fi
  [ -n "$pid" ] || { cat "$out/run.log"; fail "no $extra process to signal"; }
  start=$(date +%s.%N)
  kill -TERM "$pid"
  # On failure end the whole job (fsirun, mpirun and the ranks all name the run directory), so
  # that no rank of it outlives the test.
  wait_status run 10 ||
    { pkill -KILL -f -- "--output $out/run( |\$)"; fail "still running 10 s after SIGTERM"; }
  took=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }')
  cat "$out/run.log"
  [ "$(cat "$out/run.status")" = 143 ] || fail "exit status $(cat "$out/run.status"), expected 143"
  grep -q "fluid: stopped by SIGTERM after step [0-9]* .*last checkpoint: " "$out/run.log" ||
    fail "no stop message from the fluid"
  grep -q "solid: stopped by SIGTERM after step [0-9]* .*last checkpoint: " "$out/run.log" ||
    fail "no stop message from the solid"
  grep -q "^\[fsirun\] stopped by SIGTERM: each program names its last checkpoint above" \
    "$out/run.log" || fail "fsirun did not report the stop"
  grep -q "the job failed" "$out/run.log" && fail "fsirun called the stop a failure"
  f=$(ls "$out/run/checkpoints/"fluid_*.h5) s=$(ls "$out/run/checkpoints/"solid_*.h5)
  [ "$(attribute "$f" step)" = "$(attribute "$s" step)" ] || fail "checkpoints of different steps: $f $s"
  step=$(attribute "$f" step)
  echo "both stopped after step $step in $took s"
  fsirun "$out/resumed.log" --set time.end_time=$(seconds $((step + 20))) \
    --restart "$out/run" --output "$out/resumed" || { cat "$out/resumed.log"; fail "resume failed"; }
  grep -q "^solid_steps: $((step + 20))$" "$out/resumed/solid-summary.yaml" ||
    { cat "$out/resumed.log"; fail "the resumed run did not end at step $((step + 20))"; }
  echo "PASS: exit 143 after $took s, both at step $step, resumed"
  ;;
fsi_kill)
  # extra: the program to kill (default solid); a 4th argument N sets mpirun's
  # odls_base_sigkill_timeout to N s, as docs/operations.md recommends for clean stops: mpirun then
  # takes 2 N s to end the survivor, so only the survivor's own process watch can end it in time.
  victim=${extra:-solid} patience=${4:-}
  survivor=$([ "$victim" = solid ] && echo fluid || echo solid)
  [ -z "$patience" ] || export OMPI_MCA_odls_base_sigkill_timeout=$patience
  background run --set time.end_time=10 --set checkpoint.every_steps=200
  for _ in $(seq 600); do ls "$out/run/checkpoints/"solid_*.h5 > /dev/null 2>&1 && break; sleep 0.1; done
  sleep 1
  pid=$(pid_of "$victim" run)
  [ -n "$pid" ] || { cat "$out/run.log"; fail "no $victim process to kill"; }
  start=$(date +%s.%N)
  kill -KILL "$pid"
  if [ -n "$patience" ]; then
    # The survivor's processes must end within 10 s. mpirun itself (Open MPI 4.1) returns only
    # 2 x the timeout after a process died, even when all have ended - measured with two shell
    # scripts, no MPI at all.
    for _ in $(seq 100); do pgrep -f "^$bin/$survivor .*--output $out/run( |\$)" > /dev/null || break; sleep 0.1; done
    pgrep -f "^$bin/$survivor .*--output $out/run( |\$)" > /dev/null &&
      { cat "$out/run.log"; fail "the $survivor still runs 10 s after the $victim was killed"; }
    took=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }')
    # Its message is printed at once, but mpirun forwards output only after its kill loop (it
    # blocks for the timeout): wait for the job's natural end, within 2 x the timeout.
    wait_status run $((2 * patience + 10)) || fail "mpirun did not end within 2 x $patience + 10 s"
  else
    wait_status run 10 || fail "the $survivor still runs 10 s after the $victim was killed"
    took=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }')
  fi
  cat "$out/run.log"
  [ "$(cat "$out/run.status")" != 0 ] || fail "exit status 0 after the $victim was killed"
  if [ -n "$patience" ]; then
    grep -q "$survivor: error: the $victim program's rank [0-9]* (pid $pid on .*) has ended while the $survivor waited for" "$out/run.log" ||
      fail "the $survivor did not name the killed $victim (pid $pid)"
  else
    grep -q "exited on signal 9\|has ended while the $survivor waited" "$out/run.log" ||
      fail "no message naming the killed process"
  fi
  # kill -9 may land while the victim writes a checkpoint (more likely under ASan): its .tmp then
  # stays, incomplete by name, ignored by --restart and removed by the next run in that directory
  # (checkpoint_series.cpp). The survivor ended by its own error path and must leave none.
  ls "$out/run/checkpoints/${survivor}_"*.tmp 2> /dev/null && fail "the $survivor left a .tmp file"
  unset OMPI_MCA_odls_base_sigkill_timeout
  # Resume 100 steps past the newest solid checkpoint, from the run directory itself.
  step=$(attribute "$(ls "$out/run/checkpoints/"solid_*.h5 | tail -n 1)" step)
  fsirun "$out/resumed.log" --set time.end_time=$(seconds $((step + 100))) \
    --set checkpoint.every_steps=200 --restart "$out/run" --output "$out/resumed" ||
    { cat "$out/resumed.log"; fail "resume failed"; }
  grep -q "\[fluid\] restarted from .*fluid_$(printf %08d $step).h5" "$out/resumed.log" ||
    { cat "$out/resumed.log"; fail "the fluid did not resume at the solid's step $step"; }
  grep -q "^solid_steps: $((step + 100))$" "$out/resumed/solid-summary.yaml" ||
    fail "the resumed run did not end at step $((step + 100))"
  echo "PASS: the $survivor ended (job status $(cat "$out/run.status")) $took s after kill -9 of the $victim, resumed at $step"
  ;;
*) fail "unknown mode $mode" ;;
esac
