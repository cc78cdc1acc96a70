#!/usr/bin/env python3
"""The shape of a surrogate table: along each axis, how many steps between neighbouring nodes go the way
the physics says (ΔP_c falls with w and with T, and rises with κ̂) and which go the other way, by how much.

Usage: python3 bench/table_shape_report.py [TABLE]   (default data/surrogate/static_d02.csv)
"""
import sys
from collections import defaultdict

table = sys.argv[1] if len(sys.argv) > 1 else "data/surrogate/static_d02.csv"
f = {}
for line in open(table):
    if not line[0].isdigit():
        continue
    t, w, k, v = (float(x) for x in line.split(",")[:4])
    f[(t, w, k)] = v
names, signs = ["T", "w", "kappa_hat"], [-1, -1, +1]  # the expected sign of the step along each axis
for axis in range(3):
    steps, against = 0, []
    lines = defaultdict(list)
    for key in f:
        lines[tuple(x for i, x in enumerate(key) if i != axis)].append(key)
    for keys in lines.values():
        keys.sort(key=lambda q: q[axis])
        for a, b in zip(keys, keys[1:]):
            steps += 1
            change = f[b] / f[a] - 1.0
            if change * signs[axis] < 0:
                against.append((change, a, b))
    print(f"along {names[axis]}: {len(against)} of {steps} steps against the expected sign")
    for change, a, b in sorted(against, key=lambda c: -abs(c[0]))[:5]:
        print(f"  {change:+.1%} from (T/R0, w/R0, kappa_hat) = {a} to {b}")
