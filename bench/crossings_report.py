#!/usr/bin/env python3
"""Who crossed the membrane in a finished run, and where (crossings.csv of `pcrit simulate`).

    python3 bench/crossings_report.py RUN [RUN ...]

RUN is a run folder (crossings.csv, summary.json) or, as docs/data keeps runs, NAME.csv with
NAME.json and NAME_crossings.csv beside it.

crossings.csv has one row per fluid particle on the wrong side of the membrane at a sample (plasma
inside, cytoplasm outside), with its depth past the membrane (distance to the nearest triangle) and
its gap to the nearest wall. Per particle this prints the samples it was on the wrong side, its
deepest point and its wall gaps, and calls it
  held:    it stayed within the range of the fluid–membrane barrier (0.3 d by default,
           run_options.coupling.barrier_range_over_d · d), which pushes a wrong-side particle back
           through the membrane: a particle at the membrane, a small fraction of a spacing past the
           piecewise-flat surface;
  escaped: deeper than that at some sample, where nothing pushes it back (it slipped between the
           vertices into or out of the cell);
and "at a wall" when its wall gap stayed below the fluid–wall spring's range (0.3 d by default): a
plasma particle in the film between a membrane pressed on the wall and that wall.
Then the largest number on the wrong side at one sample, all and escaped only.
"""
import csv
import json
import os
import sys
from collections import defaultdict

from block_verdict_replay import run_paths


def report(d):
    trajectory_path, summary_path = run_paths(d)
    # crossings.csv beside trajectory.csv in a run folder; NAME_crossings.csv beside docs/data's NAME.csv.
    crossings_path = (d[:-4] + "_crossings.csv" if d.endswith(".csv")
                      else os.path.join(os.path.dirname(trajectory_path), "crossings.csv"))
    with open(summary_path) as f:
        summary = json.load(f)
    scene = summary["scene"]
    d_um = scene["d-over-r0"] * scene["r0-um"]
    coupling = summary["run_options"]["coupling"]
    barrier_um = coupling["barrier_range_over_d"] * d_um
    film_um = coupling["fluid_wall_range_over_d"] * d_um
    rows = list(csv.DictReader(open(crossings_path)))
    by_id, by_t = defaultdict(list), defaultdict(list)
    for r in rows:
        by_id[r["particle_id"]].append(r)
        by_t[r["t_s"]].append(r)
    print(f"{d}: {summary['outcome']} at {summary['t_sim_s']:.4f} s, dp {summary['dp_pa']} Pa, d {d_um:.3f} um, "
          f"barrier range {barrier_um:.3f} um, fluid-wall range {film_um:.3f} um; "
          f"{len(by_id)} particle(s) on the wrong side at some sample")
    escaped_ids = set()
    for pid, rs in sorted(by_id.items(), key=lambda kv: float(kv[1][0]["t_s"])):
        depth = [float(r["depth_um"]) for r in rs]
        gap = [float(r["wall_gap_um"]) for r in rs]
        kind = "held" if max(depth) < barrier_um else "escaped"
        if kind == "escaped":
            escaped_ids.add(pid)
        if max(gap) < film_um:
            kind += ", at a wall"
        first = rs[0]
        print(f"  id {pid:>5} {first['phase']:<9} {kind + ':':<17} {len(rs):5d} samples, t {float(first['t_s']):.4f}-"
              f"{float(rs[-1]['t_s']):.4f} s, first at x,y,z ({float(first['x_um']):.2f}, {float(first['y_um']):.2f}, "
              f"{float(first['z_um']):.2f}) um, depth <= {max(depth):.3f} um, wall gap {min(gap):.3f}-{max(gap):.3f} um")
    most = max((len(v) for v in by_t.values()), default=0)
    most_escaped = max((sum(r["particle_id"] in escaped_ids for r in v) for v in by_t.values()), default=0)
    print(f"  largest count at one sample: {most}; of escaped particles: {most_escaped}")
    if "fluid_crossing_particles" in summary:  # counted at every step (a summary without it: a run made before
        # crossings were counted at every step, which has only the largest count at a sample)
        print(f"  at every step: largest count {summary['fluid_crossings']}, {summary['fluid_crossing_particles']} "
              f"particles in all ({len(by_id)} of them at a sample); {summary['crossing_check_mismatches']} of {summary['crossing_checks']} samples "
              f"differed from the winding number of every particle")
    else:
        print(f"  run's fluid_crossings (largest at a sample) {summary['fluid_crossings']}")


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    for d in sys.argv[1:]:
        report(d)
