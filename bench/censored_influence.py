#!/usr/bin/env python3
"""How far a censored node's value reaches beyond its table cell (docs/model.md, "Censored nodes").

Doubles F at every censored node of TABLE and reports, by distance in table cells from the nearest
censored node's cell, the largest relative change of `pcrit predict` at uncensored points of a
T × w grid (G_s 5 µN/m, κ 2e-19 J). Usage:
  python3 bench/censored_influence.py [TABLE] [PCRIT]
TABLE (optional; '' or '-' for the default): a surrogate table with the optional fifth column
`censored`. Without one the script builds its own from the SYNTHETIC stand-in
data/surrogate/standin_synthetic.csv with its tight corner node (smallest T/R0 and smallest w/R0,
T 2.6, w 1.7 µm) censored on every κ̂ slice, as the coupled SPH column's corner is ("no passage
without lysis", docs/results.md), and writes it to a temporary folder.
PCRIT: the binary (default $PCRIT, else build/pcrit). About 1800 `pcrit predict` calls.
"""
import atexit, json, os, shutil, subprocess, sys, tempfile

STANDIN = os.path.relpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), '..',
                                       'data', 'surrogate', 'standin_synthetic.csv'))
table = sys.argv[1] if len(sys.argv) > 1 and sys.argv[1] not in ('', '-') else None
pcrit = sys.argv[2] if len(sys.argv) > 2 else os.environ.get('PCRIT', 'build/pcrit')
tmp = tempfile.mkdtemp()
atexit.register(shutil.rmtree, tmp, ignore_errors=True)


def corner_censored(src, dst):
    """The stand-in's nodes with a `censored` column: 1 at the smallest T/R0 and w/R0, 0 elsewhere."""
    lines = open(src).read().splitlines()
    rows = [l for l in lines if l and not l.startswith('#')][1:]
    t_min = min(float(r.split(',')[0]) for r in rows)
    w_min = min(float(r.split(',')[1]) for r in rows)
    with open(dst, 'w') as out:
        for l in lines:
            if l.startswith('#'):  # the provenance lines (source, resolution, code_version, ...): the loader needs them
                if l.startswith('# command:'):
                    l = (f'# command: bench/censored_influence.py ({src} with its smallest T/R0, '
                         'smallest w/R0 node censored on every kappa_hat slice)')
                out.write(l + '\n')
            elif l.startswith('t_over_r0'):
                assert l.split(',') == ['t_over_r0', 'w_over_r0', 'kappa_hat', 'f'], f'unexpected header in {src}'
                out.write(l + ',censored\n')
            elif l:
                t, w = (float(x) for x in l.split(',')[:2])
                out.write(l + (',1' if (t, w) == (t_min, w_min) else ',0') + '\n')


label = table
if table is None:
    table = os.path.join(tmp, 'standin_corner_censored.csv')
    corner_censored(STANDIN, table)
    label = f'{STANDIN} with its corner node censored'
lines = open(table).read().splitlines()
header = [l for l in lines if not l.startswith('#')][0].split(',')
assert header[-1] == 'censored', 'the table has no censored column'
rows = [l.split(',') for l in lines if l and not l.startswith('#')][1:]
t_axis = sorted({float(r[0]) for r in rows})
w_axis = sorted({float(r[1]) for r in rows})
censored = {(float(r[0]), float(r[1])) for r in rows if r[4] == '1'}
doubled = os.path.join(tmp, 'doubled.csv')
with open(doubled, 'w') as out:
    for l in lines:
        f = l.split(',')
        if not l.startswith('#') and len(f) == 5 and f[4] == '1':
            f[3] = repr(2.0 * float(f[3]))
        out.write(','.join(f) + '\n')

r0_um = 3.9
def cell(v, axis):  # index of the cell holding v (the last cell for the top node)
    return min(max(i for i, a in enumerate(axis) if a <= v * (1 + 1e-9)), len(axis) - 2)

def predict(tab, t_um, w_um):
    path = os.path.join(tmp, 'p.json')
    subprocess.run([pcrit, 'predict', '--table', tab, '--t-um', f'{t_um:.4f}', '--w-um', f'{w_um:.4f}',
                    '--gs-n-per-m', '5e-6', '--kappa-j', '2e-19', '--json', path], check=True, capture_output=True)
    j = json.load(open(path))
    return (j['dp_c_lower_bound_pa'] if j['censored'] else j['dp_c_pa']), j['censored']

t_lo, t_hi, w_lo, w_hi = t_axis[0] * r0_um, t_axis[-1] * r0_um, w_axis[0] * r0_um, w_axis[-1] * r0_um
by_distance = {}
for i in range(29):
    for j in range(31):
        t_um, w_um = t_lo + (t_hi - t_lo) * i / 28, w_lo + (w_hi - w_lo) * j / 30
        a, is_censored = predict(table, t_um, w_um)
        if is_censored:
            continue
        b, _ = predict(doubled, t_um, w_um)
        ci, cj = cell(t_um / r0_um, t_axis), cell(w_um / r0_um, w_axis)
        d = min(max(abs(ci - cell(t, t_axis)), abs(cj - cell(w, w_axis))) for t, w in censored)
        by_distance[d] = max(by_distance.get(d, 0.0), abs(b / a - 1.0))
print(f'{label}: censored node(s) doubled; largest |relative change| of uncensored predictions')
for d in sorted(by_distance):
    print(f'  {d} cell(s) from a censored cell: {100 * by_distance[d]:.2f} %')
