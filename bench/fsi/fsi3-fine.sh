#!/usr/bin/env bash
# bench/fsi/fsi3-fine.sh OUT_BASE [FLUID_H]
#
# Turek-Hron FSI3 at a level finer than a session allows (default the 2.5 mm validation level:
# fluid 2.5 mm near the flag, solid 1.5x as coarse, the scene's defaults otherwise), from rest to
# t = 8 s on 2 fluid + 1 solid ranks. About 3 hours on 2 idle cores, so it checkpoints every
# 10 minutes of wall time and resumes: run the same command again after a stop (Ctrl-C, SIGTERM,
# the end of a session) and it continues from the newest checkpoint, in a new part directory:
#
#   OUT_BASE/part-1, part-2, ...    each a run directory (fsirun --output); part-N+1 restarts
#                                   from the checkpoints of part-N (docs/operations.md, Restart)
#
# When a part reaches t = 8 s it holds the summary; the statistics of the last part's own periods
# are printed (build/bin/fsi-statistics). The tip is periodic from about t = 4 s at 5 mm, so a last
# part that starts later still has a dozen periods. Environment: FSI_BUILD (default build).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=${FSI_BUILD:-$root/build}
base=${1:?usage: bench/fsi/fsi3-fine.sh OUT_BASE [FLUID_H]}
fluid_h=${2:-0.0025}
solid_h=$(awk -v h="$fluid_h" 'BEGIN { printf "%.6g", 1.5 * h }')
mkdir -p "$base"

last=0
while [ -d "$base/part-$((last + 1))" ]; do last=$((last + 1)); done
if [ "$last" -gt 0 ] && grep -qs "^wall_time_s:" "$base/part-$last/summary.yaml"; then
  echo "[fsi3-fine] $base/part-$last has reached the end of the run" >&2
  exec "$build/bin/fsi-statistics" "$base/part-$last"
fi

args=(turek-hron-fsi3 --np-fluid 2 --set fluid.mesh.size="$fluid_h" --set solid.mesh.size="$solid_h"
  --set checkpoint.every_seconds=600 --no-plot)
if [ "$last" -gt 0 ]; then
  if ! ls "$base/part-$last/checkpoints"/solid_*.h5 > /dev/null 2>&1; then
    echo "[fsi3-fine] $base/part-$last has no checkpoint to resume from; delete it to start again" >&2
    exit 1
  fi
  args+=(--restart "$base/part-$last")
fi
next=$base/part-$((last + 1))
echo "[fsi3-fine] $(date -u +%FT%TZ) part $((last + 1)): fsirun ${args[*]} --output $next" >&2
status=0
"$build/bin/fsirun" "${args[@]}" --output "$next" || status=$?
if grep -qs "^wall_time_s:" "$next/summary.yaml"; then
  "$build/bin/fsi-statistics" "$next"
else
  echo "[fsi3-fine] stopped (status $status); run the same command again to resume" >&2
fi
exit "$status"
