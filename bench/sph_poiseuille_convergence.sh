#!/bin/sh
# SPH Poiseuille convergence table and plot, from the slow tests' printed lines.
# Plane and 2:1 duct, linear and quadratic wall, 5/10/20 across, and the duct from a disordered
# packing.
# Writes docs/sph_poiseuille_convergence.csv and docs/img/sph_poiseuille_convergence.png.
# Usage: bench/sph_poiseuille_convergence.sh [build-dir]
B=${1:-build}
LOG=/tmp/pcrit_poiseuille_$$.log
$B/tests/slow_tests --gtest_filter='SphPoiseuilleSlow.*' > $LOG 2>&1
python3 - $LOG > docs/sph_poiseuille_convergence.csv <<'PY'
import re, sys
print("case,wall_velocity,n_across,q_error_pct,q_error_vs_particle_quadrature_pct,centreline_error_pct,steps")
pat = re.compile(r"^\[(\w+)(, jittered)?\] (plane|duct)\s+n =\s*(\d+): .*?\(exact [^,]+, ([-+\d.]+) %; exact on the particles ([-+\d.]+) %\), "
                 r"u_c [^(]+\(exact [^,]+, ([-+\d.]+) %\), (\d+) steps")
seen = set()  # the lattice ducts run twice (their own test and the disordered comparison)
for line in open(sys.argv[1]):
    m = pat.match(line)
    if m and m.group(0) not in seen:
        seen.add(m.group(0))
        wall, jit, case, n, q, qp, uc, steps = m.groups()
        print(f"{case}{'_disordered' if jit else ''},{wall},{n},{float(q):.3f},{float(qp):.3f},{float(uc):.3f},{steps}")
PY
grep -E "OK|FAILED" $LOG | grep SphPoiseuilleSlow
rm -f $LOG
gnuplot bench/sph_poiseuille_plot.gp 2>/dev/null || echo "gnuplot failed (plot not updated)"
cat docs/sph_poiseuille_convergence.csv
