#!/usr/bin/env python3
"""The default table's node spacing alone: its interpolation error on a smooth F of the same steepness.

Samples the SYNTHETIC stand-in F = A exp(a/(t w)) (1 + b κ̂/(t w)²) (calibration/standin_model.cpp; it
falls 18 × from w 1.5 to 3.4 µm at T 2.6 µm, the default table 7–8 ×) at the nodes of TABLE,
writes that table to a temporary folder, and compares `pcrit predict` on it with the closed form at the
off-node points of bench/static_table_offnode.sh. With no mesh scatter in it, what remains is the spacing's
share of the default table's error (docs/results.md, "The default table").
Usage: python3 bench/table_spacing_check.py [TABLE] [PCRIT]
"""
import math, os, subprocess, sys, tempfile

table = sys.argv[1] if len(sys.argv) > 1 else "data/surrogate/static_d02.csv"
pcrit = sys.argv[2] if len(sys.argv) > 2 else "build/pcrit"
R0_UM, GS = 3.9, 5e-6
POINTS = [(3.0, 2.4, 2e-19), (2.75, 1.65, 1e-19), (2.75, 2.55, 4e-19), (3.05, 1.95, 0.3e-19), (3.35, 2.25, 2e-19),
          (3.35, 3.2, 1.2e-19), (3.65, 1.65, 5e-19), (3.65, 2.85, 0.3e-19), (4.0, 2.0, 2e-19), (4.0, 3.2, 6e-19),
          (2.8, 2.9, 2e-19), (3.3, 1.7, 2e-19), (3.6, 2.6, 2e-19)]


def shape(t, w, k):
    x = t * w
    return math.exp(1.33 / x) * (1.0 + k / (x * x))


NORM = 3.56 / shape(3.0 / R0_UM, 2.4 / R0_UM, 0.0026)
rows = [l.split(",") for l in open(table) if l[0].isdigit()]
axes = [sorted({float(r[i]) for r in rows}) for i in range(3)]
with tempfile.TemporaryDirectory() as tmp:
    path = os.path.join(tmp, "standin_on_grid.csv")
    with open(path, "w") as f:
        f.write("# source: SYNTHETIC stand-in on the grid of " + table + "\n# resolution: none (closed form)\n"
                "# code_version: bench/table_spacing_check.py\n# command: python3 bench/table_spacing_check.py\n"
                "t_over_r0,w_over_r0,kappa_hat,f\n")
        for k in axes[2]:
            for t in axes[0]:
                for w in axes[1]:
                    f.write(f"{t!r},{w!r},{k!r},{NORM * shape(t, w, k)!r}\n")
    errs = []
    for t, w, kappa in POINTS:
        out = subprocess.run([pcrit, "predict", "--table", path, "--t-um", str(t), "--w-um", str(w), "--gs-n-per-m",
                              str(GS), "--kappa-j", str(kappa)], capture_output=True, text=True, check=True).stdout
        exact = NORM * shape(t / R0_UM, w / R0_UM, kappa / (GS * (R0_UM * 1e-6) ** 2)) * GS / (R0_UM * 1e-6)
        errs.append(float(out.split()[1]) / exact - 1)
        print(f"T {t} µm, w {w} µm, κ {kappa:.2g} J: {100 * errs[-1]:+.2f} %")
print(f"{len(errs)} points: rms {100 * math.sqrt(sum(e * e for e in errs) / len(errs)):.2f} %, "
      f"max {100 * max(abs(e) for e in errs):.2f} %")
