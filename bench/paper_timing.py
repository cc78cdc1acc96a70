#!/usr/bin/env python3
"""Where a `pcrit simulate` cell is at the times the paper's Fig. 4 text names (docs/results.md).

    python3 bench/paper_timing.py RUN [...]

RUN is a finished run's folder or docs/data's NAME.csv (+ NAME.json). The paper shows
its 2.4 Pa cell at t = 0.02 s and 0.25 s ("eventually stuck in the contraction") and its 6 Pa cell at
t = 0.11 s ("illustrates the passage"). For each run: x_c and the front (x_max) at those times, when the front
and the centre reach the tip (x = l3 + l1 + l2 in the model's frame), and the mobility of the approach,
(Δx_c / Δt) · μ_out / ΔP over x_c 7 → 11 µm (the cell still in the chamber's end and the taper's start).
In Stokes flow the approach speed goes as ΔP/μ, so the mobility is one number for a given geometry and
cell start, whatever ΔP, G_s or the density scale: a run's times scale as μ/ΔP.
"""
import json
import sys

from block_verdict_replay import read_positions, run_paths

PAPER_TIMES_S = (0.02, 0.11, 0.25)
APPROACH_UM = (7.0, 11.0)
X_C, X_MAX = 1, 3  # columns of read_positions' samples


def read_finished_run(d):
    """A finished run's summary (ΔP, μ, geometry) and its samples (t, x_c, x_min, x_max)."""
    trajectory, summary = run_paths(d)
    with open(summary) as f:
        return json.load(f), read_positions(trajectory)


def first_time(rows, column, x_um):
    """The first sample time at which rows' column reaches x_um (nan if it never does)."""
    return next((r[0] for r in rows if r[column] >= x_um), float("nan"))


def at(rows, t_s):
    return min(rows, key=lambda r: abs(r[0] - t_s))


def main():
    print("run  dp_pa  gs  outcome  " + "  ".join(f"x_c/front@{t}s" for t in PAPER_TIMES_S)
          + "  t_front_tip  t_xc_tip  mobility_um_per_s_per_(Pa/Pa.s)")
    for d in sys.argv[1:]:
        s, rows = read_finished_run(d)
        sc = s["scene"]
        tip_um = sc["l3-um"] + sc["l1-um"] + sc["l2-um"]
        cols = []
        for t in PAPER_TIMES_S:
            r = at(rows, t)
            cols.append(f"{r[X_C]:.2f}/{r[X_MAX]:.2f}")
        t0, t1 = (first_time(rows, X_C, x) for x in APPROACH_UM)
        dp = s.get("dp_pa", sc.get("dp-pa"))
        mobility = (APPROACH_UM[1] - APPROACH_UM[0]) / (t1 - t0) * sc["mu-out-pa-s"] / dp
        print(f"{d}  {dp:g}  {sc['gs-n-per-m']:.4g}  {s.get('outcome')}  " + "  ".join(cols)
              + f"  {first_time(rows, X_MAX, tip_um):.3f}  {first_time(rows, X_C, tip_um):.3f}  {mobility:.3e}")


if __name__ == "__main__":
    main()
