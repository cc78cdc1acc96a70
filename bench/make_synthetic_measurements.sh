#!/usr/bin/env bash
# Makes SYNTHETIC measured ΔP_c (default data/measured/synthetic_example.csv), a test bed for `pcrit fit`.
# For the worked example in docs/results.md, drawn from a surrogate table (default the stand-in,
# data/surrogate/standin_synthetic.csv) at known moduli with 5 % Gaussian noise. Not measurements.
# Usage: [TABLE=… CELL_GROUPS="name:gs …" SOURCE=… T_RANGE="lo hi" W_RANGE="lo hi"] bench/make_synthetic_measurements.sh [build/pcrit] [out.csv]
#   (T_RANGE, W_RANGE in µm, default the stand-in's 2.6 4.0 and 1.7 3.2; the coarse SPH table has w 2.4–3.2)
#   TABLE may name several tables (space-separated), one model as `--table` repeated. A draw where the model
#   has only a lower bound (a censored cell: no passage without lysis) is left out, and stderr says so.
set -euo pipefail
PCRIT=${1:-build/pcrit}
OUT=${2:-data/measured/synthetic_example.csv}
TABLE=${TABLE:-data/surrogate/standin_synthetic.csv}
table_args=""
for t in $TABLE; do table_args="$table_args --table $t"; done
CELL_GROUPS=${CELL_GROUPS:-"healthy:5.3e-6 ring:16e-6 trophozoite:21e-6"}
SOURCE=${SOURCE:-synthetic stand-in}
read -r T_LO T_HI <<< "${T_RANGE:-2.6 4.0}"
read -r W_LO W_HI <<< "${W_RANGE:-1.7 3.2}"
N=25
{
  echo "# SYNTHETIC example data (not measurements): surrogate $TABLE,"
  echo "# kappa = 2e-19 J, groups name:G_s [N/m] $CELL_GROUPS (moduli as quoted from Suresh et al. 2005),"
  echo "# T uniform in [$T_LO, $T_HI] um, w uniform in [$W_LO, $W_HI] um, sigma = 5 % of the true dp_c, Gaussian noise, awk srand(2026)."
  echo "# made by: bench/make_synthetic_measurements.sh"
  echo "t_um,w_um,dp_c_pa,sigma_pa,group,source"
  awk -v n=$N -v groups="$CELL_GROUPS" -v t0="$T_LO" -v t1="$T_HI" -v w0="$W_LO" -v w1="$W_HI" 'BEGIN { srand(2026); ng = split(groups, g, " ");
    for (k = 1; k <= ng; ++k) { split(g[k], p, ":");
      for (i = 0; i < n; ++i) { t = t0 + (t1 - t0) * rand(); w = w0 + (w1 - w0) * rand();
        u1 = rand(); if (u1 < 1e-12) u1 = 1e-12; z = sqrt(-2 * log(u1)) * cos(6.283185307179586 * rand());
        printf "%s %.3f %.3f %s\n", p[1], t, w, p[2] " " z } } }' |
  while read -r group t w gs z; do
    # shellcheck disable=SC2086  # a word list of options
    dp=$("$PCRIT" predict --model surrogate $table_args --t-um "$t" --w-um "$w" --gs-n-per-m "$gs" --kappa-j 2e-19 |
         awk '$1 == "dp_c_pa" && $2 ~ /^[0-9.eE+-]+$/ {print $2}')
    if [ -z "$dp" ]; then echo "left out: $group T $t w $w µm (the model gives only a lower bound there)" >&2; continue; fi
    awk -v t="$t" -v w="$w" -v dp="$dp" -v z="$z" -v g="$group" -v src="$SOURCE" \
      'BEGIN { s = 0.05 * dp; printf "%.3f,%.3f,%.4g,%.3g,%s,%s\n", t, w, dp + s * z, s, g, src }'
  done
} > "$OUT"
echo "wrote $OUT"
