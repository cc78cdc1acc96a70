"""One CSV row from a `pcrit critical --json` result: the given labels, then ΔP_c, its bracket, the wall time and
the standard error over mesh turns (empty without --replicas).

Usage: python3 bench/critical_json_row.py RESULT.json LABEL [LABEL ...]
A missing or unreadable result (the run failed; its message is on stderr) leaves the numbers empty.
"""
import json
import sys

path, labels = sys.argv[1], sys.argv[2:]
try:
    result = json.load(open(path))
except (OSError, ValueError):
    result = {}
num = lambda x: "" if x is None else repr(x)
lo, hi = (result.get("bracket_pa") or [None, None])[:2]
fields = [result.get("dp_c_pa"), lo, hi, result.get("wall_s"), result.get("dp_c_error_pa")]
print(",".join(labels + [num(v) for v in fields]))
