#!/usr/bin/env python3
"""ΔP_c against the observation time, from finished coupled runs (the observation rule of
solver/run/outcome_detector.hpp: a cell is blocked when it has not passed t_obs after its front
entered the taper).

Each run gives its dwell, from the front's entry into the taper to the rear's passage of the tip (or,
for a run that ended without passing, a lower bound: to its last sample). Under t_obs a run is passed
if its dwell is at most t_obs, blocked if it sat in the funnel longer than t_obs without passing, and
unknown if it ended before either, except that a run the noise-floor rule ended (its centre at rest)
counts as blocked under every t_obs. For each t_obs and each start (mesh turn and lateral offset) this
prints the bracket: the highest blocked and the lowest passing pressure.

    python3 bench/observation_threshold.py RUN [RUN ...] [--t-obs-over-tau 100 200 300 500 700]

RUN as in bench/block_verdict_replay.py (a run folder, or NAME.csv with NAME.json). Runs of one
scene and options only: the script reads ΔP and the start from each summary and nothing else.
"""
import argparse
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from block_verdict_replay import funnel_um, read_run  # noqa: E402


def dwell(summary, rows):
    """(t_entry, dwell_s, passed): the front's entry into the taper and the time to the passage, or to the
    last sample for a run that did not pass (passed False); (None, None, False) if it never entered."""
    x_tip, x_taper = funnel_um(summary, rows)
    t_entry = None
    for t, _, x_min, x_max in rows:
        if t_entry is None and x_max > x_taper:
            t_entry = t
        if x_min > x_tip:
            return t_entry, t - t_entry, True
    return t_entry, (None if t_entry is None else rows[-1][0] - t_entry), False


def verdict(d, passed, at_rest, t_obs):
    if d is None:
        return "unknown"
    if passed and d <= t_obs:
        return "passed"
    return "blocked" if d >= t_obs or at_rest else "unknown"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--t-obs-over-tau", nargs="+", type=float, default=[100, 200, 300, 500, 700],
                    help="observation times [τ_cell]")
    a = ap.parse_args()
    runs = []
    for r in a.runs:
        s, rows = read_run(r)
        if not rows:
            continue
        t_entry, d, passed = dwell(s, rows)
        start = (s["scene"].get("cell-turn-deg", 0.0), s["run_options"]["coupling"].get("cell_offset_y_m", 0.0) * 1e6)
        at_rest = s.get("outcome") == "blocked" and s.get("block_rule") == "noise-floor"
        runs.append((s["dp_pa"], start, t_entry, d, passed, at_rest, s["tau_cell_s"], r))
    runs.sort()
    print("dp_pa,turn_deg,offset_y_um,t_entry_s,dwell_s,dwell_over_tau,passed,run")
    for dp, start, t_entry, d, passed, at_rest, tau, r in runs:
        fmt = lambda v, f: "" if v is None else format(v, f)
        end = "yes" if passed else "no, at rest" if at_rest else "no (to the last sample)"
        print(f"{dp:g},{start[0]:g},{start[1]:g},{fmt(t_entry, '.4f')},{fmt(d, '.4f')},{fmt(None if d is None else d / tau, '.0f')},"
              f"{end},{r}")
    print()
    print("t_obs_over_tau,t_obs_s,turn_deg,offset_y_um,highest_blocked_pa,lowest_passed_pa,unknown_pa")
    taus = {round(tau, 9) for *_, tau, _ in runs}
    if len(taus) != 1:
        sys.exit(f"runs with different τ_cell {sorted(taus)}: one scene at a time")
    tau = taus.pop()
    for n in a.t_obs_over_tau:
        t_obs = n * tau
        for start in sorted({r[1] for r in runs}):
            of_start = [(dp, verdict(d, passed, at_rest, t_obs)) for dp, st, _, d, passed, at_rest, _, _ in runs
                       if st == start]
            blocked = [dp for dp, v in of_start if v == "blocked"]
            passing = [dp for dp, v in of_start if v == "passed"]
            unknown = [dp for dp, v in of_start if v == "unknown"]
            hb = max(blocked) if blocked else math.nan
            lp = min(passing) if passing else math.nan
            note = " (not monotone)" if blocked and passing and hb > lp else ""
            print(f"{n:g},{t_obs:.4g},{start[0]:g},{start[1]:g},{hb:g},{lp:g}{note},{' '.join(f'{u:g}' for u in unknown)}")


if __name__ == "__main__":
    main()
