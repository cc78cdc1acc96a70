# Does another axis variable make the SPH table's (T, w) interpolation more accurate (issue 7)?
# The table has 3 nodes per axis, so ln F is bilinear in (T/R0, w/R0) on each κ̂ slice; bilinear is
# invariant under affine maps of an axis, so a table written with axis c - x^-p interpolates in x^-p.
# Scored on the 8 off-node SPH points (data/sweeps/sph_d03_offnode.sqlite, the table's own spacing)
# and on the hold-out of the middle nodes along T and along w (twice the spacing).
# Usage: python3 bench/surrogate_axis_check.py [build/pcrit]   (writes its tables under /tmp)
import json, math, sqlite3, subprocess, sys
R0 = 3.9
PCRIT = sys.argv[1] if len(sys.argv) > 1 else "build/pcrit"
def load(path):
    prov, rows = [], []
    for l in open(path):
        if l.startswith("#"): prov.append(l)
        elif l.startswith("t_over_r0"): head = l
        else: rows.append([float(x) for x in l.split(",")])
    return prov, head, rows
prov, head, rows = load("data/surrogate/sph_d03.csv")
def g(x, p, c):
    return x if p == 0 else c - x ** (-p)
C = {0: 0, 1: 3.0, 2: 4.0, 3: 6.0}
def write(p_t, p_w, path):
    with open(path, "w") as f:
        f.writelines(prov); f.write(head)
        for r in rows:
            f.write(f"{g(r[0], p_t, C[p_t]):.10g},{g(r[1], p_w, C[p_w]):.10g},{r[2]:.10g},{r[3]:.10g}\n")
def predict(path, t_um, w_um, k, gs, p_t, p_w):
    tt = g(t_um / R0, p_t, C[p_t]) * R0
    ww = g(w_um / R0, p_w, C[p_w]) * R0
    out = subprocess.run([PCRIT, "predict", "--model", "surrogate", "--table", path, "--t-um", repr(tt), "--w-um", repr(ww),
                          "--gs-n-per-m", repr(gs), "--kappa-j", repr(k)], capture_output=True, text=True)
    if out.returncode: sys.exit(out.stdout + out.stderr)
    return float(out.stdout.split()[1])
db = sqlite3.connect("data/sweeps/sph_d03_offnode.sqlite")
keys = {k: json.loads(j) for k, j in db.execute("select key, inputs_json from keys")}
off = []
for inp, dpc in db.execute("select inputs_json, dp_c_pa from critical where status='converged'"):
    s = keys[json.loads(inp)["evaluation_key"]]["scene"]
    off.append((s["t-um"], s["w-um"], s["kappa-j"], s["gs-n-per-m"], dpc))
# hold-out: per kappa slice and the other axis' node, the middle node from the two ends, linear in g.
ts = sorted({r[0] for r in rows}); ws = sorted({r[1] for r in rows}); ks = sorted({r[2] for r in rows})
F = {(r[0], r[1], r[2]): r[3] for r in rows}
def holdout(p, axis):
    errs = []
    for k in ks:
        for o in (ws if axis == "t" else ts):
            pts = [(x, F[(x, o, k)] if axis == "t" else F[(o, x, k)]) for x in (ts if axis == "t" else ws)]
            (x0, f0), (x1, f1), (x2, f2) = pts
            a, b, c = (g(x, p, C[p]) for x in (x0, x1, x2))
            fr = (b - a) / (c - a)
            pred = math.exp(math.log(f0) + fr * (math.log(f2) - math.log(f0)))
            errs.append(pred / f1 - 1)
    return errs
def rms(e): return 100 * (sum(x * x for x in e) / len(e)) ** 0.5
print("p_T p_w | off-node rms max [%] | hold-out T rms max | hold-out w rms max")
for p_t in (0, 1, 2, 3):
    for p_w in (0, 1, 2, 3):
        path = f"/tmp/pcrit_axis_check_t{p_t}w{p_w}.csv"
        write(p_t, p_w, path)
        e = [predict(path, t, w, k, gs, p_t, p_w) / d - 1 for t, w, k, gs, d in off]
        ht, hw = holdout(p_t, "t"), holdout(p_w, "w")
        print(f"{p_t} {p_w} | {rms(e):5.1f} {100*max(map(abs,e)):5.1f} | {rms(ht):5.1f} {100*max(map(abs,ht)):5.1f} | "
              f"{rms(hw):5.1f} {100*max(map(abs,hw)):5.1f} | " + " ".join(f"{100*x:+.0f}" for x in e))
