#!/usr/bin/env python3
"""bench/fsi/table.py RUN_DIR... — the FSI rows of docs/validation.md from coupled runs' summary.yaml.

A run directory that also holds statistics.yaml (written by build/bin/fsi-statistics RUN_DIR, which
re-analyses a finished run, e.g. a run made before drag and lift were filtered) takes its
statistics from there; its footer line says so.

For each run: the six tip quantities and the forces with their errors against Turek & Hron (2006)
(the reference Oks et al. 2022, Table 1, use; in summary.yaml as <key>_error) and against the refined
2010 values, then dt, steps, wall time and ranks. Prints Markdown. No dependencies beyond Python 3.
"""
import os
import sys

# Turek et al. (2010) refined FSI3 reference, as quoted by the Feel++ benchmark book
# (docs/references.md).
REF_2010_FSI3 = {
    "tip_x_mean": -2.88e-3, "tip_x_amplitude": 2.72e-3, "tip_x_frequency": 10.9,
    "tip_y_mean": 1.47e-3, "tip_y_amplitude": 34.99e-3, "tip_y_frequency": 5.5,
    "drag_mean": 460.5, "drag_amplitude": 27.74, "lift_mean": 2.50, "lift_amplitude": 153.91,
}
# Turek & Hron (2006), the values the scenes' coupling.reference blocks hold (turek_hron.yaml).
REF_2006 = {
    "turek-hron-fsi3": {
        "tip_x_mean": -2.69e-3, "tip_x_amplitude": 2.53e-3, "tip_x_frequency": 10.9,
        "tip_y_mean": 1.48e-3, "tip_y_amplitude": 34.38e-3, "tip_y_frequency": 5.3,
        "drag_mean": 457.3, "drag_amplitude": 22.66, "lift_mean": 2.22, "lift_amplitude": 149.78},
    "turek-hron-fsi2": {
        "tip_x_mean": -14.58e-3, "tip_x_amplitude": 12.44e-3, "tip_x_frequency": 3.8,
        "tip_y_mean": 1.23e-3, "tip_y_amplitude": 80.6e-3, "tip_y_frequency": 2.0,
        "drag_mean": 208.83, "drag_amplitude": 73.75, "lift_mean": 0.88, "lift_amplitude": 234.2},
}
KEYS = ["tip_x_mean", "tip_x_amplitude", "tip_x_frequency", "tip_y_mean", "tip_y_amplitude",
        "tip_y_frequency", "drag_mean", "drag_amplitude", "lift_mean", "lift_amplitude"]
SCALE = {"tip_x_mean": 1e3, "tip_x_amplitude": 1e3, "tip_y_mean": 1e3, "tip_y_amplitude": 1e3}


def read_summary(path):
    values = {}
    with open(path) as f:
        for line in f:
            if line.startswith("#") or ":" not in line:
                continue
            key, _, value = line.partition(":")
            value = value.strip().strip('"')
            try:
                values[key.strip()] = float(value)
            except ValueError:
                values[key.strip()] = value
    return values


def main(dirs):
    fsi3 = True
    print("| run | quantity | this run | T&H 2006 | error 2006 | error 2010 |")
    print("|---|---|---:|---:|---:|---:|")
    footer = []
    for d in dirs:
        s = read_summary(f"{d}/summary.yaml")
        reanalysed = os.path.exists(f"{d}/statistics.yaml")
        if reanalysed:
            # The statistics come from statistics.yaml alone: drop the run's own first, so that a
            # key the re-analysis did not write (a signal without statistics) does not survive.
            stats = read_summary(f"{d}/statistics.yaml")
            for k in [k for k in s if k.startswith(("tip_", "drag_", "lift_"))] + ["periodic"]:
                s.pop(k, None)
            s.update(stats)
        name = d.rstrip("/").split("/")[-1]
        fsi3 = s.get("scene") == "turek-hron-fsi3"
        for k in KEYS:
            if k not in s:
                continue
            scale = SCALE.get(k, 1.0)
            ref = REF_2006.get(s.get("scene"), {}).get(k)
            err = s.get(f"{k}_error")
            ref_text = f"{ref * scale:.4g}" if isinstance(ref, float) else "—"
            err_text = f"{100 * err:+.1f} %" if isinstance(err, float) else "—"
            e2010 = "—"
            if fsi3 and k in REF_2010_FSI3:
                r = REF_2010_FSI3[k]
                e2010 = f"{100 * (s[k] - r) / abs(r):+.1f} %"
            unit = " [mm]" if k in SCALE else (" [Hz]" if "frequency" in k else " [N/m]")
            periodic = s.get(k.rsplit("_", 1)[0] + "_periodic")
            flag = "" if periodic in (None, "true", 1.0, True) else " (not periodic)"
            print(f"| {name} | {k}{unit}{flag} | {s[k] * scale:.4g} | {ref_text} | {err_text} | {e2010} |")
        footer.append(f"- {name}: fluid {int(s.get('nodes', 0))} nodes on {int(s.get('ranks', 0))} rank(s), "
                      f"solid {int(s.get('solid_nodes', 0))} nodes on {int(s.get('solid_ranks', 0))}, "
                      f"dt = {s.get('dt', 0):.3g} s, {int(s.get('steps', 0))} steps to t = "
                      f"{s.get('end_time', 0):.3g} s, wall {s.get('wall_time_s', 0) / 60:.1f} min; "
                      f"`{s.get('command', '')}`"
                      + (f"; statistics by `build/bin/fsi-statistics RUN_DIR"
                         f"{(' --set ' + s['overrides']) if s.get('overrides') else ''}` "
                         f"(force_harmonics {int(s.get('force_harmonics', -1))})"
                         if reanalysed else ""))
    print()
    print("\n".join(footer))


if __name__ == "__main__":
    main(sys.argv[1:])
