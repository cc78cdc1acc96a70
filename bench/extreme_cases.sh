#!/usr/bin/env bash
# Stiff and extreme cases through both forward models (docs/results.md, "Extreme cases"):
# - the static threshold: `pcrit quasi-static` (L-BFGS) ramped in DP_STEP_FRAC × 3.56 G_s/R0 steps to the
#   fold, with the worst area and volume change over its equilibria, at the coupled run's contact (0.1 µm
#   film, 200 G_s/R0 load) so that the two models meet one wall;
# - one coupled run at 1.25 × that threshold (or the case's own ΔP), to T_MAX and then on to 2, 4 …
#   × T_MAX while undecided (RETRIES times), at the density scale that holds the estimated Re at
#   RE_MAX: outcome, dt, membrane sub-steps, wall time, the worst area and volume error, the fluid
#   crossings, the density scale.
# Both at D (default 0.3 R0), one thread each, one case after the other. Resumable: a case already in
# the CSV is not run again. Writes docs/data/extreme_cases.csv; the runs' JSON go to $OUT. CASES="a b"
# runs only the cases named (two such lists, each into its own CSV, use both cores); SIM_EXTRA adds options
# to the coupled runs (the table's: SIM_EXTRA="--membrane-background-pressure on"). STATIC_ONLY=1
# runs the static threshold alone (then name another CSV).
set -euo pipefail
cd "$(dirname "$0")/.."
D=${D:-0.3}
T_MAX=${T_MAX:-0.2}
RETRIES=${RETRIES:-2}
RE_MAX=${RE_MAX:-0.1}
DP_STEP_FRAC=${DP_STEP_FRAC:-0.05}
OUT=${OUT:-/tmp/extreme_cases}
PCRIT=${PCRIT:-build/pcrit}  # a copy keeps a long run apart from rebuilds
csv=${CSV:-docs/data/extreme_cases.csv}
mkdir -p "$OUT"
export OMP_NUM_THREADS=1
header="case,args,static_exit,static_dp_c_pa,static_lo_pa,static_hi_pa,static_wall_s,static_max_area_change,static_max_volume_change,static_max_strain,coupled_dp_pa,coupled_exit,coupled_outcome,coupled_t_s,dt_s,dt_limit,membrane_substeps,coupled_wall_s,max_area_error,max_volume_error,fluid_crossings,reynolds,mach,density_scale,coupled_message"
[ -f "$csv" ] || echo "$header" > "$csv"

# name | scene options | coupled ΔP [Pa] ("" = 1.25 × the static threshold)
cases=(
  "healthy||"
  "gs_16uN|--gs-n-per-m 16e-6|"
  "gs_21uN|--gs-n-per-m 21e-6|"
  "gs_53uN|--gs-n-per-m 53e-6|"
  "gs_100uN|--gs-n-per-m 100e-6|"
  "kappa_0|--kappa-j 0|"
  "kappa_1e-18|--kappa-j 1e-18|"
  "kd_1000x|--kd-over-gs 1e5|"
  "kv_1000x|--kv-over-gs-per-r0 1e6|"
  "w_1.5|--w-um 1.5|"
  "w_3.5|--w-um 3.5|"
  "t_2.6|--t-um 2.6|"
  "t_4.0|--t-um 4.0|"
  "taper_3um|--l2-um 3|"
  "taper_30um|--l2-um 30 --taper-angle-deg 8|"
  "w_1.0_area|--w-um 1.0|72"  # 1.25 × the ΔP where the static push refuses it (volume_drift)
  "dp_0.1|--density-scale 200|0.1"  # Re ≤ 0.024 at S 200 (the viscous dt limit ∝ S): the seconds a verdict needs
  "dp_100||100"
)
for c in "${cases[@]}"; do
  IFS='|' read -r name args dp <<< "$c"
  grep -q "^$name," "$csv" && continue
  if [ -n "${CASES:-}" ] && [[ " $CASES " != *" $name "* ]]; then continue; fi
  echo "== $name ($args)" >&2
  a=(); [ -n "$args" ] && read -r -a a <<< "$args"
  gs=5e-6
  for ((k = 0; k + 1 < ${#a[@]}; ++k)); do [ "${a[k]}" = --gs-n-per-m ] && gs=${a[k + 1]}; done
  step=$(awk -v g="$gs" -v f="$DP_STEP_FRAC" 'BEGIN { printf "%.4g", f * 3.56 * g / 3.9e-6 }')
  qs="$OUT/$name.quasi_static.json"
  t0=$(date +%s.%N)
  set +e
  "$PCRIT" quasi-static --config data/scenes/wu2015.toml --equilibrium-solver lbfgs --d-over-r0 "$D" \
    --wall-range-max-um 0.1 --wall-load-over-gs-per-r0 200 \
    --dp-step-pa "$step" --dp-max-pa 5000 "${a[@]}" --json "$qs" > "$OUT/$name.quasi_static.log" 2>&1
  qs_exit=$?
  set -e
  qs_wall=$(awk -v a="$t0" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }')
  static=$(python3 - "$qs" "$qs_exit" <<'PY'
import json, sys
path, code = sys.argv[1], int(sys.argv[2])
try:
    j = json.load(open(path))
except Exception:
    print(",,,,,"); sys.exit()
lo, hi = j.get("bracket_pa", [None, None])
st = j.get("states", [])
mx = lambda k: max((abs(s[k]) for s in st), default=float("nan"))
print(f'{j.get("dp_c_pa")},{lo},{hi},{mx("area_change"):.3g},{mx("volume_change"):.3g},{mx("max_strain"):.3g}')
PY
)
  IFS=',' read -r s_dpc s_lo s_hi s_area s_vol s_strain <<< "$static"
  if [ -z "$dp" ]; then
    dp=$(awk -v h="$s_hi" 'BEGIN { if (h == "" || h + 0 <= 0) print ""; else printf "%.4g", 1.25 * h }')
  fi
  if [ -n "${STATIC_ONLY:-}" ] || [ -z "$dp" ]; then
    why="no static threshold to drive at"; [ -n "${STATIC_ONLY:-}" ] && why="static threshold only"
    echo "$name,\"$args\",$qs_exit,$s_dpc,$s_lo,$s_hi,$qs_wall,$s_area,$s_vol,$s_strain,,,,,,,,,,,,,,,$why" >> "$csv"
    continue
  fi
  sim="$OUT/$name.simulate.json"
  t0=$(date +%s.%N)
  set +e
  "$PCRIT" simulate --config data/scenes/wu2015.toml --d-over-r0 "$D" --dp-pa "$dp" --t-max-s "$T_MAX" --undecided-retries "$RETRIES" \
    --reynolds-max "$RE_MAX" "${a[@]}" ${SIM_EXTRA:-} \
    --json "$sim" > "$OUT/$name.simulate.log" 2>&1
  sim_exit=$?
  set -e
  sim_wall=$(awk -v a="$t0" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }')
  coupled=$(python3 - "$sim" "$OUT/$name.simulate.log" <<'PY'
import json, sys
try:
    j = json.load(open(sys.argv[1]))
except Exception:
    last = [l.strip() for l in open(sys.argv[2]) if l.strip()][-1:] or [""]
    print(",,,,,,,,,,,," + last[0].replace(",", ";").replace('"', "'")); sys.exit()
j = j.get("summary", j)
g = lambda k: j.get(k, "")
print(f'{g("outcome")},{g("t_sim_s")},{g("dt_s")},{g("dt_limit")},{g("membrane_substeps")},'
      f'{g("wall_s")},{g("max_area_error")},{g("max_volume_error")},{g("fluid_crossings")},{g("reynolds")},{g("mach")},'
      f'{g("density_scale")},')
PY
)
  echo "$name,\"$args\",$qs_exit,$s_dpc,$s_lo,$s_hi,$qs_wall,$s_area,$s_vol,$s_strain,$dp,$sim_exit,$coupled" >> "$csv"
  tail -1 "$csv" >&2
done
