#!/usr/bin/env python3
"""bench/fsi/drift.py RUN_DIR [--fields] — the immersed flag's shape drift in a coupled run.

The drift columns of docs/validation.md ("Solid mesh"). From RUN_DIR/solid-qoi.csv, at each upward
crossing of tip_y through the window level (1 mm, near FSI3's mean) at least 0.5 s after the last
one: the time, tip_x there ("ux straight": how far the tip comes back), the lowest tip_x and the
extremes of tip_y over the next 0.19 s (one FSI3 period), the elastic energy at the crossing, and,
when the run wrote them, volume_ratio, j_min and j_max (det F at the quadrature points).
With --fields, also the nodal det F of every solid.h5 output step (min, max, standard deviation,
mean; read with h5dump from Debian's hdf5-tools), the scatter whose growth the docs quote.
No dependencies beyond Python 3.
"""
import csv
import re
import subprocess
import sys

LEVEL_MM = 1.0
MIN_GAP_S = 0.5
PERIOD_S = 0.19


def crossings(run_dir):
    rows = list(csv.DictReader(open(f"{run_dir}/solid-qoi.csv")))
    t = [float(r["time"]) for r in rows]
    x = [1e3 * float(r["tip_x"]) for r in rows]
    y = [1e3 * float(r["tip_y"]) for r in rows]
    energy = [float(r["elastic_energy"]) for r in rows]
    volume = "j_min" in rows[0]
    print("| t [s] | ux straight [mm] | ux min [mm] | uy max [mm] | uy min [mm] | elastic energy [J/m] |"
          + (" volume ratio | j_min | j_max |" if volume else ""))
    print("|---:|---:|---:|---:|---:|---:|" + ("---:|---:|---:|" if volume else ""))
    last = -1e9
    for i in range(1, len(t)):
        up = y[i - 1] < LEVEL_MM <= y[i]
        if not up or t[i] - last < MIN_GAP_S:
            continue
        last = t[i]
        j = i
        while j < len(t) and t[j] < t[i] + PERIOD_S:
            j += 1
        line = (f"| {t[i]:.3f} | {x[i]:.3f} | {min(x[i:j]):.3f} | {max(y[i:j]):.2f} | "
                f"{min(y[i:j]):.2f} | {energy[i]:.3f} |")
        if volume:
            r = rows[i]
            line += f" {float(r['volume_ratio']):.5f} | {float(r['j_min']):.4f} | {float(r['j_max']):.4f} |"
        print(line)


def nodal_jacobian(run_dir):
    h5 = f"{run_dir}/solid.h5"
    steps = subprocess.run(["h5ls", f"{h5}/steps"], capture_output=True, text=True, check=True)
    print("\n| output step | det F min | det F max | std | mean |")
    print("|---|---:|---:|---:|---:|")
    for name in (line.split()[0] for line in steps.stdout.splitlines() if line.strip()):
        dump = subprocess.run(["h5dump", "-d", f"/steps/{name}/J", "-y", "-w", "0", h5],
                              capture_output=True, text=True, check=True).stdout
        data = dump[dump.index("DATA {") + 6:dump.rindex("}")]
        values = [float(v) for v in re.split(r"[,\s]+", data) if v and v != "}"]
        mean = sum(values) / len(values)
        std = (sum((v - mean) ** 2 for v in values) / len(values)) ** 0.5
        print(f"| {name} | {min(values):.4f} | {max(values):.4f} | {std:.5f} | {mean:.5f} |")


if __name__ == "__main__":
    if len(sys.argv) < 2 or sys.argv[1].startswith("-"):
        sys.exit(__doc__)
    crossings(sys.argv[1])
    if "--fields" in sys.argv[2:]:
        nodal_jacobian(sys.argv[1])
