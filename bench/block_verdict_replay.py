#!/usr/bin/env python3
"""Replay the blocked/passed detector (solver/run/outcome_detector.cpp) on a finished run.

Its three rules: displacement (the centre moved less than block_displacement_over_r0 R0 over the
window), noise-floor (--rule noise-floor: the least-squares drift over the window within Z standard
errors of zero, from the centre's jitter as the run measures it; --z, default 3) and observation
(--rule observation: not passed one window after the front entered the taper).

One run under a long blocked window holds the verdicts of every shorter window: the detector
only reads the sampled centre x_c(t) and the cell's extent, and trajectory.csv has every sample.
For each window (in τ_cell, the unit of --block-window-over-tau) this prints the first sample at
which that window would have said "blocked" or the cell passed the tip, with x_c there.

    python3 bench/block_verdict_replay.py RUN_DIR [RUN_DIR ...] [--windows 20 100 300 1000] [--rule RULE]

RUN_DIR holds trajectory.csv and summary.json from `pcrit simulate`; a path NAME.csv is read with
NAME.json as its summary (how docs/data keeps runs). Cold starts only (the tip is
the first one downstream of the cell's initial rear). A run with --block-probe-um is replayed as
if there were no probe, so only up to its probe time (probe_t_s). A run still going has no
summary.json yet: give --tau-s (μ R0 / G_s, with μ_in = μ_out), and the default scene's geometry
and detector options are assumed (data/scenes/wu2015.toml, the run options' defaults).
"""
import argparse
import csv
import json
import math
import os
import sys


# What replay() reads from a summary, as the default scene and run options have it.
DEFAULT_SUMMARY = {"scene": {"l1-um": 7.6, "l2-um": 12.0, "l3-um": 4.4, "r0-um": 3.9},
                   "run_options": {"block_displacement_over_r0": 0.01, "ramp_over_tau": 2.0}}


def run_paths(d):
    """(trajectory.csv, summary.json) of a run folder, or (NAME.csv, NAME.json) as docs/data keeps runs."""
    if d.endswith(".csv"):
        return d, d[:-4] + ".json"
    return os.path.join(d, "trajectory.csv"), os.path.join(d, "summary.json")


def read_run(d, tau_s=None):
    trajectory, path = run_paths(d)
    if os.path.exists(path):
        with open(path) as f:
            s = json.load(f)
    elif tau_s is not None:
        s = dict(DEFAULT_SUMMARY, outcome="running", t_sim_s=float("nan"))
    else:
        sys.exit(f"{d}: no summary.json (a run still going?); give --tau-s")
    if tau_s is not None:
        s["tau_s"] = s["tau_cell_s"] = tau_s
    else:  # the window's τ follows the more viscous fluid (block_window_s), the ramp's μ_out (tau_s)
        s["tau_cell_s"] = s["block_window_s"] / s["run_options"]["block_window_over_tau"]
    return s, read_positions(trajectory)


def read_positions(path):
    """(t_s, x_c_um, x_min_um, x_max_um) per sample of a trajectory.csv."""
    return [(r["t_s"], r["x_c_um"], r["x_min_um"], r["x_max_um"]) for r in read_trajectory(path)]


def read_trajectory(path):
    """The samples of a trajectory.csv as dicts of floats, up to the first incomplete line."""
    rows = []
    with open(path) as f:
        for r in csv.DictReader(f):
            try:
                rows.append({k: float(v) for k, v in r.items()})
            except (TypeError, ValueError):
                break  # the line being written by a running job, or cut short by an interrupted one
    return rows


def quadratic_residual(block):
    """R.m.s. residual of the least-squares quadratic through [(t, x)], n − 3 degrees of freedom."""
    t_mid = 0.5 * (block[0][0] + block[-1][0])
    half = max(0.5 * (block[-1][0] - block[0][0]), 1e-300)
    x_mid = block[len(block) // 2][1]
    u = [(t - t_mid) / half for t, _ in block]
    b = [x - x_mid for _, x in block]
    m = [[sum(a ** (i + j) for a in u) for j in range(3)] + [sum(bb * a ** i for a, bb in zip(u, b))] for i in range(3)]
    for i in range(3):  # Gauss–Jordan with partial pivoting on the normal equations
        k = max(range(i, 3), key=lambda r: abs(m[r][i]))
        m[i], m[k] = m[k], m[i]
        for r in range(3):
            if r != i:
                f = m[r][i] / m[i][i]
                m[r] = [p - f * q for p, q in zip(m[r], m[i])]
    c = [m[i][3] / m[i][i] for i in range(3)]
    ss = sum((bb - c[0] - c[1] * a - c[2] * a * a) ** 2 for a, bb in zip(u, b))
    return math.sqrt(ss / max(1, len(block) - 3))


def median(v):
    v = sorted(v)
    h = len(v) // 2
    return v[h] if len(v) % 2 else 0.5 * (v[h - 1] + v[h])


def drift_fit(pts):
    """(least-squares slope of x against t, Σ(t − t̄)²) of [(t, x)], about the first point."""
    t0, x0 = pts[0]
    tm = sum(t - t0 for t, _ in pts) / len(pts)
    xm = sum(x - x0 for _, x in pts) / len(pts)
    stt = sum((t - t0 - tm) ** 2 for t, _ in pts)
    stx = sum((t - t0 - tm) * (x - x0 - xm) for t, x in pts)
    return (stx / stt if stt > 0 else 0.0), stt


def funnel_um(summary, rows):
    """(x_tip, x_taper_start) [µm] of the funnel the run is judged in (cell_run.cpp: the first tip past
    the cell's initial rear)."""
    sc = summary["scene"]
    length_um = sc["l1-um"] + sc["l2-um"] + sc["l3-um"]
    x_tip = length_um * (math.floor(rows[0][2] / length_um) + 1.0)
    return x_tip, x_tip - sc["l2-um"]


class NoiseFloor:
    """The noise-floor rule's state: noise blocks of 5 τ, σ_x the median over the window."""

    def __init__(self, window, block_samples, z):
        self.window, self.block_samples, self.z = window, block_samples, z
        self.block, self.noise = [], []

    def stopped(self, kept, t, x):
        self.block.append((t, x))
        if len(self.block) >= max(4, self.block_samples):
            self.noise.append((t, quadratic_residual(self.block)))
            self.block = []
        self.noise = [(tb, r) for tb, r in self.noise if tb > t - self.window]
        drift, stt = drift_fit(kept)
        if not self.noise or stt <= 0:
            return False
        return abs(drift) <= self.z * median([r for _, r in self.noise]) / math.sqrt(stt)


def replay(summary, rows, window_over_tau, rule="displacement", z=3.0):
    """First (t_s, verdict, x_c_um) under this window, or (t_end, 'none', x_c) if neither happened."""
    sc, opt = summary["scene"], summary["run_options"]
    x_tip, x_taper = funnel_um(summary, rows)
    window = window_over_tau * summary["tau_cell_s"]
    stop_um = opt["block_displacement_over_r0"] * sc["r0-um"]
    earliest = opt["ramp_over_tau"] * summary["tau_s"] + window  # cell_run.cpp
    t_probe = summary.get("probe_t_s")
    front = 0  # index of the oldest sample kept: the newest one at least one window old
    t_entry = None  # when the front entered the taper
    noise = None
    if rule == "noise-floor":
        noise = NoiseFloor(window, round(5.0 / opt.get("sample_interval_over_tau", 0.25)), z)
    for i, (t, x, x_min, x_max) in enumerate(rows):
        if t_probe is not None and t > t_probe + 1e-7:  # the CSV keeps 9 digits of t
            return rows[i - 1][0], "probe", rows[i - 1][1]
        if x_min > x_tip:
            return t, "passed", x
        if t_entry is None and x_max > x_taper:
            t_entry = t
        if rule == "observation":
            if t_entry is not None and t - t_entry >= window:
                return t, "blocked", x
            continue
        while front + 1 < i and rows[front + 1][0] <= t - window:
            front += 1
        kept = [(r[0], r[1]) for r in rows[front:i + 1]] if noise else None
        stopped_now = noise.stopped(kept, t, x) if noise else None
        if rows[front][0] <= t - window:
            stopped = stopped_now if noise else abs(x - rows[front][1]) < stop_um
            if x_max > x_taper and t >= earliest and stopped:
                return t, "blocked", x
    return rows[-1][0], "none", rows[-1][1]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--windows", nargs="+", type=float, default=[20, 100, 300, 1000], help="windows [τ_cell]")
    ap.add_argument("--tau-s", type=float, help="τ_cell [s] (instead of the summary's tau_s)")
    ap.add_argument("--rule", choices=["displacement", "noise-floor", "observation"], default="displacement")
    ap.add_argument("--z", type=float, default=3.0, help="noise-floor rule: standard errors of the drift")
    a = ap.parse_args()
    print("run,window_over_tau,window_s,verdict,t_s,x_c_um,run_outcome,run_t_s")
    for d in a.runs:
        s, rows = read_run(d, a.tau_s)
        if not rows:
            print(f"{d}: no samples", file=sys.stderr)
            continue
        for w in a.windows:
            t, v, x = replay(s, rows, w, a.rule, a.z)
            print(f"{d},{w:g},{w * s['tau_cell_s']:.4g},{v},{t:.4f},{x:.3f},{s.get('outcome', '?')},{s.get('t_sim_s', float('nan')):.4f}")


if __name__ == "__main__":
    main()
