#!/usr/bin/env python3
"""bench/fsi/spectrum.py RUN_DIR [COLUMN...] — harmonic amplitudes of a coupled run's signals.

Over the tip's periodic window of RUN_DIR/summary.yaml (tip_y_window_start/end, two periods), the
amplitude of each column of RUN_DIR/qoi.csv at the frequencies k / (window length), k = 0..59
(trapezoidal DFT), printed as "index:amplitude" with the index in half-harmonics of the tip's y
frequency (2 = its fundamental, 4 = twice it), keeping those above 5 % of the largest k >= 1.
This is how docs/validation.md ("Forces of the immersed flag") tells the forces' noise band from
their harmonics. Columns default to lift, drag, tip_y. No dependencies beyond Python 3.
"""
import csv
import math
import sys


def window(run_dir):
    values = {}
    with open(f"{run_dir}/summary.yaml") as f:
        for line in f:
            key, _, value = line.partition(":")
            values[key.strip()] = value.strip()
    return float(values["tip_y_window_start"]), float(values["tip_y_window_end"])


def main(run_dir, columns):
    a, b = window(run_dir)
    with open(f"{run_dir}/qoi.csv") as f:
        rows = [r for r in csv.DictReader(f) if a <= float(r["time"]) <= b]
    t = [float(r["time"]) for r in rows]
    for column in columns:
        y = [float(r[column]) for r in rows]
        amplitudes = []
        for k in range(60):
            w = 2 * math.pi * k / (b - a)
            c = s = 0.0
            for i in range(len(t) - 1):
                h = 0.5 * (t[i + 1] - t[i])
                c += h * (y[i] * math.cos(w * t[i]) + y[i + 1] * math.cos(w * t[i + 1]))
                s += h * (y[i] * math.sin(w * t[i]) + y[i + 1] * math.sin(w * t[i + 1]))
            amplitudes.append((1 if k == 0 else 2) * math.hypot(c, s) / (b - a))
        top = max(amplitudes[1:])
        kept = [f"{k}:{amplitudes[k]:.3g}" for k in range(60) if k == 0 or amplitudes[k] > 0.05 * top]
        print(column, " ".join(kept))


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2:] or ["lift", "drag", "tip_y"])
