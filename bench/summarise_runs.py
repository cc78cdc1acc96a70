#!/usr/bin/env python3
"""One CSV row per finished `pcrit simulate` run folder under OUT (those with a summary.json).

Usage: summarise_runs.py OUT CSV NAME_REGEX
NAME_REGEX (Python, named groups) parses each folder's name into the leading columns, e.g.
'^(?P<variant>.+)_dp(?P<dp_pa>[^_]+)$'. Folders whose name does not match are skipped. Rows are sorted
by those columns, numerically where they are numbers. Prints the rows too.
"""
import csv
import json
import os
import re
import sys


def key(value):
    try:
        return (0, float(value), "")
    except ValueError:
        return (1, 0.0, value)


def main():
    out, csv_path, pattern = sys.argv[1], sys.argv[2], re.compile(sys.argv[3])
    rows = []
    for name in os.listdir(out):
        m = pattern.match(name)
        summary = os.path.join(out, name, "summary.json")
        if not m or not os.path.isfile(summary):
            continue
        j = json.load(open(summary))
        last = list(csv.DictReader(open(os.path.join(out, name, "trajectory.csv"))))[-1]
        row = dict(m.groupdict())
        # Runs before session 24 do not write block_window_s.
        row.update(block_window_s="%.4f" % j["block_window_s"] if "block_window_s" in j else "",
                   outcome=j["outcome"], t_sim_s="%.4f" % j["t_sim_s"], x_c_um="%.2f" % float(last["x_c_um"]),
                   front_um="%.2f" % float(last["x_max_um"]), steps=j["steps"], wall_s="%.0f" % j["wall_s"],
                   reynolds="%.3f" % j["reynolds"], mach="%.3f" % j["mach"],
                   max_area_error="%.4f" % j["max_area_error"], max_volume_error="%.4f" % j["max_volume_error"],
                   fluid_crossings=j["fluid_crossings"])
        rows.append(row)
    if not rows:
        sys.exit("no finished runs under " + out)
    groups = list(pattern.groupindex)
    rows.sort(key=lambda r: [key(r[g]) for g in groups])
    with open(csv_path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    for r in rows:
        print(",".join(str(v) for v in r.values()))


if __name__ == "__main__":
    main()
