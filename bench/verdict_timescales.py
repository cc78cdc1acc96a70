#!/usr/bin/env python3
"""The time scales a blocked verdict rests on, measured on finished coupled runs (docs/results.md,
"The blocked verdict"):

- the centre's jitter σ_x: the r.m.s. residual of a quadratic over each 5 τ of samples (the noise-floor
  rule's measure, solver/run/outcome_detector.cpp), the median over the run's last W;
- a blocked run's relaxation time τ_r: x_c(t) = x_∞ − A e^{−t/τ_r} fitted by least squares to the samples
  from the last time the centre moved faster than V_FIT (10 µm/s) over 5 τ, with τ_r on a log grid;
  also the travel left, x_∞ − x_c(end), and the drift over the last W;
- a passed run's longest pause in the funnel: the longest stretch over which the drift over W stayed below
  the displacement rule's 0.01 R0 per W, i.e. what a window of that length would have called blocked.

    python3 bench/verdict_timescales.py RUN [RUN ...] [--window-over-tau 20]

RUN as for bench/block_verdict_replay.py (a run folder, or NAME.csv with NAME.json).
"""
import argparse
import math

from block_verdict_replay import drift_fit, funnel_um, median, quadratic_residual, read_run

V_FIT_UM_PER_S = 10.0


def relaxation(pts):
    """(τ_r [s], A [µm], x_∞ [µm], r.m.s. residual [µm]) of the best exponential approach."""
    t0 = pts[0][0]
    best = None
    for k in range(121):
        tau = 1e-4 * 10 ** (k / 30)  # 0.1 ms … 1 s
        e = [math.exp(-(t - t0) / tau) for t, _ in pts]
        n, se, see = len(pts), sum(e), sum(a * a for a in e)
        sx, sex = sum(x for _, x in pts), sum(a * x for a, (_, x) in zip(e, pts))
        det = n * see - se * se
        if det <= 0:
            continue
        x_inf, b = (see * sx - se * sex) / det, (n * sex - se * sx) / det  # x = x_inf + b e
        ss = sum((x - x_inf - b * a) ** 2 for a, (_, x) in zip(e, pts))
        if best is None or ss < best[3]:
            best = (tau, -b, x_inf, ss)
    tau, a, x_inf, ss = best
    return tau, a, x_inf, math.sqrt(ss / len(pts))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--window-over-tau", type=float, default=20.0)
    a = ap.parse_args()
    print("run,outcome,t_end_s,tau_cell_s,jitter_nm,drift_um_per_s,tau_r_ms,tau_r_over_tau_cell,travel_left_nm,"
          "fit_rms_nm,longest_pause_ms")
    for d in a.runs:
        s, rows = read_run(d)
        tc = s["tau_cell_s"]
        w = a.window_over_tau * tc
        block = max(4, round(5.0 / s["run_options"].get("sample_interval_over_tau", 0.25)))
        pts = [(r[0], r[1]) for r in rows]
        late = [p for p in pts if p[0] >= pts[-1][0] - w]
        res = [quadratic_residual(pts[k:k + block]) for k in range(0, len(pts) - block + 1, block)
               if pts[k][0] >= pts[-1][0] - w]
        jitter = median(res) * 1e3 if res else float("nan")
        drift = drift_fit(late)[0]
        tau_r = amp = left = rms = float("nan")
        pause = float("nan")
        if s["outcome"] != "passed":
            start = 0
            for k in range(0, len(pts) - block, block):
                if abs(pts[k + block][1] - pts[k][1]) / (pts[k + block][0] - pts[k][0]) > V_FIT_UM_PER_S:
                    start = k + block
            if len(pts) - start > 3 * block:
                tau_r, amp, x_inf, rms = relaxation(pts[start:])
                left, rms = (x_inf - pts[-1][1]) * 1e3, rms * 1e3
        else:
            stop_um = s["run_options"]["block_displacement_over_r0"] * s["scene"]["r0-um"]
            x_taper = funnel_um(s, rows)[1]
            longest, since, j = 0.0, None, 0
            for i, (t, x, _, x_max) in enumerate(rows):
                while j + 1 < i and rows[j + 1][0] <= t - w:
                    j += 1
                slow = rows[j][0] <= t - w and x_max > x_taper and abs(x - rows[j][1]) < stop_um
                if slow and since is None:
                    since = t - w
                if not slow and since is not None:
                    longest, since = max(longest, t - since), None
            pause = longest * 1e3
        print(f"{d},{s['outcome']},{pts[-1][0]:.4f},{tc:.4g},{jitter:.3g},{drift:.3g},{tau_r * 1e3:.3g},"
              f"{tau_r / tc:.3g},{left:.3g},{rms:.3g},{pause:.3g}")


if __name__ == "__main__":
    main()
