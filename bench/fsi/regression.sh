#!/usr/bin/env bash
# bench/fsi/regression.sh [OUT_DIR]
#
# Guards the Turek-Hron FSI3 figures of the default 5 mm level (docs/validation.md, "Current
# results"): runs `build/bin/fsirun turek-hron-fsi3 --set time.end_time=5.5` from rest to its
# periodic statistics (9.4 min on two idle cores) and compares the six tip quantities of its
# summary.yaml with the values this code gave (bench/fsi/regression-fsi3.yaml). Exit 1 when one
# moved by more than its tolerance, 0 otherwise; prints a Markdown table either way.
#
# Too long for CI (the suite's coupled regression tests are fsi-tiny's): run it after a change to
# the fluid, the solid or the coupling, before the figures in docs/validation.md are quoted again.
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
OUT=${1:-$ROOT/out/fsi3-regression-$(date +%Y%m%d-%H%M%S)}
"$ROOT/build/bin/fsirun" turek-hron-fsi3 --set time.end_time=5.5 --output "$OUT"
python3 - "$OUT/summary.yaml" "$ROOT/bench/fsi/regression-fsi3.yaml" <<'PY'
import re, sys

def flat_yaml(path):
    """key: number pairs of a flat YAML file (the summaries and the reference are flat)."""
    values = {}
    with open(path) as f:
        for line in f:
            m = re.match(r"^([A-Za-z_][A-Za-z0-9_]*):\s*([-+0-9.eE]+)\s*(#.*)?$", line)
            if m:
                values[m.group(1)] = float(m.group(2))
    return values

run, ref = flat_yaml(sys.argv[1]), flat_yaml(sys.argv[2])
status = 0
print("| quantity | this run | stored | difference | tolerance | |")
print("|---|---:|---:|---:|---:|---|")
for axis in ("x", "y"):
    for what in ("mean", "amplitude", "frequency"):
        key = f"tip_{axis}_{what}"
        got, want = run.get(key), ref[key]
        tol = ref["relative_tolerance"] * abs(want)
        ok = got is not None and abs(got - want) <= tol
        status |= 0 if ok else 1
        diff = "missing" if got is None else f"{got - want:+.3e}"
        print(f"| {key} | {got} | {want} | {diff} | {tol:.3e} | {'ok' if ok else 'MOVED'} |")
sys.exit(status)
PY
