#!/usr/bin/env python3
"""Who crossed the membrane in a finished run, and where (crossings.csv of `pcrit simulate`).

    python3 bench/crossings_report.py RUN_DIR [RUN_DIR ...]

crossings.csv has one row per fluid particle on the wrong side of the membrane at a sample (plasma
inside, cytoplasm outside), with its depth past the membrane (distance to the nearest triangle) and
its gap to the nearest wall. Per particle this prints the samples it was on the wrong side, its
deepest point and its wall gaps, and calls it
  film: its wall gap stayed below the range of the fluid–wall safety spring (0.3 d by default,
        run_options.coupling.fluid_wall_range_over_d · d): a plasma particle in the film between a
        membrane pressed on the wall (its vertices held ≈ r_c = 0.1 µm off) and the wall, pushed
        off the wall by that spring, through the membrane lying inside its range;
  bulk: anywhere else at some sample (slipped between vertices into or out of the cell).
Then the largest number on the wrong side at one sample, all and bulk only.
"""
import csv
import json
import os
import sys
from collections import defaultdict


def report(d):
    with open(os.path.join(d, "summary.json")) as f:
        summary = json.load(f)
    scene = summary["scene"]
    d_um = scene["d-over-r0"] * scene["r0-um"]
    film_um = summary["run_options"]["coupling"]["fluid_wall_range_over_d"] * d_um
    rows = list(csv.DictReader(open(os.path.join(d, "crossings.csv"))))
    by_id, by_t = defaultdict(list), defaultdict(list)
    for r in rows:
        by_id[r["particle_id"]].append(r)
        by_t[r["t_s"]].append(r)
    print(f"{d}: {summary['outcome']} at {summary['t_sim_s']:.4f} s, dp {summary['dp_pa']} Pa, "
          f"d {d_um:.3f} um, film: wall gap < {film_um:.3f} um; {len(by_id)} particle(s) on the wrong side at some sample")
    bulk_ids = set()
    for pid, rs in sorted(by_id.items(), key=lambda kv: float(kv[1][0]["t_s"])):
        depth = [float(r["depth_um"]) for r in rs]
        gap = [float(r["wall_gap_um"]) for r in rs]
        kind = "film" if max(gap) < film_um else "bulk"
        if kind == "bulk":
            bulk_ids.add(pid)
        first = rs[0]
        print(f"  id {pid:>5} {first['phase']:<9} {kind}: {len(rs):5d} samples, t {float(first['t_s']):.4f}-"
              f"{float(rs[-1]['t_s']):.4f} s, first at x,y,z ({float(first['x_um']):.2f}, {float(first['y_um']):.2f}, "
              f"{float(first['z_um']):.2f}) um, depth <= {max(depth):.3f} um, wall gap {min(gap):.3f}-{max(gap):.3f} um")
    most = max((len(v) for v in by_t.values()), default=0)
    most_bulk = max((sum(r["particle_id"] in bulk_ids for r in v) for v in by_t.values()), default=0)
    print(f"  largest count at one sample: {most} (run's fluid_crossings {summary['fluid_crossings']}); "
          f"of bulk particles: {most_bulk}")


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    for d in sys.argv[1:]:
        report(d)
