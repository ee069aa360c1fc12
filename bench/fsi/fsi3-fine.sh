#!/usr/bin/env bash
# bench/fsi/fsi3-fine.sh OUT_BASE [FLUID_H]
#
# Turek-Hron FSI3 at a level too long for one sitting (default the 2.5 mm validation level:
# fluid 2.5 mm near the flag, solid 1.5x as coarse, the scene's defaults otherwise), from rest to
# t = 8 s on 2 fluid + 1 solid ranks. About 3 hours on 2 idle cores, so it checkpoints every
# 10 minutes of wall time and resumes: run the same command again after a stop (Ctrl-C, SIGTERM,
# a batch system's time limit) and it continues from the newest checkpoint, in a new part directory:
#
#   OUT_BASE/part-1, part-2, ...    each a run directory (fsirun --output); a new part restarts
#                                   from the newest part that holds a checkpoint
#                                   (docs/operations.md, Restart)
#
# When a part reaches t = 8 s the statistics are taken over all parts joined in time order
# (build/bin/fsi-statistics part-1 ... part-N: the periods that span a restart count), and written
# into the last part's statistics.yaml. Environment: FSI_BUILD (default build).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=${FSI_BUILD:-$root/build}
base=${1:?usage: bench/fsi/fsi3-fine.sh OUT_BASE [FLUID_H]}
fluid_h=${2:-0.0025}
solid_h=$(awk -v h="$fluid_h" 'BEGIN { printf "%.6g", 1.5 * h }')
mkdir -p "$base"

# The parts so far, in order (part-1, part-2, ...; a gap left by a deleted part is skipped).
parts=()
while IFS= read -r n; do parts+=("$base/part-$n"); done < <(
  find "$base" -maxdepth 1 -name 'part-*' -printf '%f\n' | sed 's/^part-//' | grep -E '^[0-9]+$' |
    sort -n)
last=0
[ ${#parts[@]} -gt 0 ] && last=${parts[-1]##*/part-}
if [ "$last" -gt 0 ] && grep -qs "^wall_time_s:" "$base/part-$last/summary.yaml"; then
  echo "[fsi3-fine] $base/part-$last has reached the end of the run" >&2
  exec "$build/bin/fsi-statistics" "${parts[@]}"
fi

args=(turek-hron-fsi3 --np-fluid 2 --set fluid.mesh.size="$fluid_h" --set solid.mesh.size="$solid_h"
  --set checkpoint.every_seconds=600 --no-plot)
# Resume from the newest part holding a checkpoint (a part killed before its first one has none).
from=""
for ((i = ${#parts[@]} - 1; i >= 0; i--)); do
  if ls "${parts[i]}/checkpoints"/solid_*.h5 > /dev/null 2>&1; then
    from=${parts[i]}
    break
  fi
done
if [ -n "$from" ]; then
  args+=(--restart "$from")
elif [ ${#parts[@]} -gt 0 ]; then
  echo "[fsi3-fine] no part in $base holds a checkpoint: starting from rest" >&2
fi
next=$base/part-$((last + 1))
echo "[fsi3-fine] $(date -u +%FT%TZ) part $((last + 1)): fsirun ${args[*]} --output $next" >&2
status=0
"$build/bin/fsirun" "${args[@]}" --output "$next" || status=$?
if grep -qs "^wall_time_s:" "$next/summary.yaml"; then
  # The parts this run descends from, then this one: a part that did not contribute (killed
  # before a checkpoint, and not resumed from) would still be joined by time, harmlessly.
  "$build/bin/fsi-statistics" "${parts[@]}" "$next"
else
  echo "[fsi3-fine] stopped (status $status); run the same command again to resume" >&2
fi
exit "$status"
