# Markdown table of a stored SPH sweep (data/sweeps/*.sqlite): each point, its bracket, status and runs.
# Usage: python3 bench/sph_table_report.py data/sweeps/sph_d03.sqlite (or a kept one under docs/data/)
import json, sqlite3, sys
db = sqlite3.connect(sys.argv[1])
keys = {k: json.loads(j) for k, j in db.execute("select key, inputs_json from keys")}
def coords(ekey):
    s = keys[ekey]["scene"]
    return s["t-um"], s["w-um"], s["kappa-j"]
evs = {}
for k, dp, out, ts, ws, c in db.execute("select key, dp_pa, outcome, t_sim_s, wall_s, created_utc from evaluations order by created_utc"):
    evs.setdefault(k, []).append((dp, out, ts, ws, c))
rows = []
since = {}  # evaluation key -> time of its previous finished point: a rerun of a point lists only its own runs
for ckey, inp, dpc, lo, hi, st, n, wall, c in db.execute("select key, inputs_json, dp_c_pa, lo_pa, hi_pa, status, evaluations, wall_s, created_utc from critical order by created_utc"):
    j = json.loads(inp); ek = j["evaluation_key"]
    t, w, kap = coords(ek)
    own = [e for e in evs.get(ek, []) if since.get(ek, "") < e[4] <= c]
    since[ek] = c
    runs = " ".join("%.2f%s" % (dp, {"blocked": "b", "passed": "p", "undecided": "u"}[o]) for dp, o, ts, ws, _ in own)
    if st.startswith("numerical_failure"):
        short = "failed: " + st.split("guard '")[1].split("'")[0]
        runs += (" " if runs else "") + "(then the guard)"
    else:
        short = st
    safety = keys[ek].get("run", {}).get("run", {}).get("substep_safety", 0.5)
    if safety != 0.5:  # a point rerun with a finer membrane sub-step than the default
        short += f" (sub-step safety {safety:g})"
    if j.get("expand_factor", 1.2) != 1.2:  # a point rerun with a narrower bracket growth than the table's 1.2
        short += f" (expand {j['expand_factor']:g})"
    rows.append((t, w, kap, dpc, lo, hi, short, n, wall, j["initial_dp_pa"], runs))
# in-progress points: evaluation keys with no critical row
done = {json.loads(inp)["evaluation_key"] for (inp,) in db.execute("select inputs_json from critical")}
print("| T [µm] | w [µm] | κ [J] | ΔP_c [Pa] | bracket [Pa] | status | runs | wall [s] | first guess [Pa] | runs (b blocked, p passed) |")
print("|---|---|---|---|---|---|---|---|---|---|")
for r in sorted(rows, key=lambda r: (r[2], r[0], r[1])):
    t, w, kap, dpc, lo, hi, st, n, wall, g, runs = r
    dps = "%.2f" % dpc if st.startswith("converged") else "—"
    his = "%.2f" % hi if hi > 0 else "—"  # no run passed yet
    print(f"| {t} | {w} | {kap:.1e} | {dps} | [{lo:.2f}, {his}] | {st} | {n} | {wall:.0f} | {g:.2f} | {runs} |")
for ek, e in evs.items():
    if ek not in done and ek in keys:
        t, w, kap = coords(ek)
        runs = " ".join("%.2f%s" % (dp, o[0]) for dp, o, ts, ws, _ in e)
        print(f"| {t} | {w} | {kap:.1e} | (in progress) | | | {len(e)} | {sum(x[3] for x in e):.0f} | | {runs} |")
# Hold-out on what is converged so far: each middle node of a 3-node axis (T 3.3 between 2.6 and 4.0,
# w 2.8 between 2.4 and 3.2, κ 2e-19 between 0.5e-19 and 8e-19) against its two neighbours along that
# axis. With only the ends the surrogate is linear in ln F there (equal spacing in T and w, in ln κ̂),
# so its prediction is their geometric mean. `pcrit predict --check-table` gives the same once the
# table is complete; this is the partial table's preliminary figure.
conv = {(r[0], r[1], r[2]): r[3] for r in rows if r[6].startswith("converged")}
axes = [sorted({k[a] for k in conv}) for a in range(3)]
held = []
for a, name in enumerate(("T", "w", "kappa")):
    if len(axes[a]) != 3: continue
    lo_v, mid_v, hi_v = axes[a]
    for k, v in conv.items():
        if k[a] != mid_v: continue
        ends = [tuple(x if i != a else e for i, x in enumerate(k)) for e in (lo_v, hi_v)]
        if all(e in conv for e in ends):
            pred = (conv[ends[0]] * conv[ends[1]]) ** 0.5
            held.append((name, k, v, pred))
if held:
    print("\n| held back along | T [µm] | w [µm] | κ [J] | ΔP_c [Pa] | from the ends [Pa] | error |")
    print("|---|---|---|---|---|---|---|")
    for name, k, v, pred in held:
        print(f"| {name} | {k[0]} | {k[1]} | {k[2]:.1e} | {v:.2f} | {pred:.2f} | {100 * (pred / v - 1):+.1f} % |")
    errs = [abs(p / v - 1) for _, _, v, p in held]
    print(f"\n{len(held)} held-back points: max |error| {100 * max(errs):.1f} %, rms {100 * (sum(e * e for e in errs) / len(errs)) ** 0.5:.1f} %")
