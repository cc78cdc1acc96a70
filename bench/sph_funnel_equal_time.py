#!/usr/bin/env python3
"""Hydraulic resistance ΔP/Q of the cell-free funnel runs over equal intervals of simulated time.

bench/sph_funnel_convergence.sh compares resolutions after equal numbers of averaging windows,
i.e. equal particle travel in smoothing lengths, which is a shorter simulated time at a finer d;
Q̄ still drifts slowly with the packing, so this compares every history over the same t intervals.
Also prints the fastest particle of the run against the typical peak (mean u_max after the
first third of the run).

Usage: python3 bench/sph_funnel_equal_time.py [history folder ...]
       (default docs/data/sph_funnel_history; ΔP from the name)
"""
import csv
import glob
import os
import re
import statistics
import sys

INTERVALS = [(0.03, 0.06), (0.06, 0.105)]


def main(folders):
    print("folder,file,t_end_s,peak_over_typical," + ",".join(f"R_{a}_{b}_pa_s_per_m3,sd_{a}_{b}_pct" for a, b in INTERVALS))
    for folder in folders:
        for path in sorted(glob.glob(os.path.join(folder, "d*_dp*.csv"))):
            dp = float(re.search(r"_dp([0-9.]+)", os.path.basename(path)).group(1))
            rows = []
            for r in csv.DictReader(open(path)):
                try:
                    rows.append((float(r["t_s"]), float(r["flow_rate_m3_per_s"]), float(r["max_velocity_m_per_s"])))
                except (TypeError, ValueError):  # the last line of a run still writing its history
                    break
            t_end = rows[-1][0]
            typical = statistics.mean(u for t, q, u in rows if t > t_end / 3)
            peak = max(u for t, q, u in rows)
            cells = []
            for a, b in INTERVALS:
                qs = [q for t, q, u in rows if a <= t <= b]
                if t_end < b or len(qs) < 2:
                    cells += ["", ""]
                    continue
                m = statistics.mean(qs)
                cells += [f"{dp / m:.4e}", f"{100 * statistics.pstdev(qs) / m:.2f}"]
            print(f"{folder},{os.path.basename(path)},{t_end:.4f},{peak / typical:.2f}," + ",".join(cells))


if __name__ == "__main__":
    main(sys.argv[1:] or ["docs/data/sph_funnel_history"])
