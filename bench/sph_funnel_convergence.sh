#!/bin/sh
# SPH convergence of the cell-free funnel: hydraulic resistance ΔP/Q against d/R0, and Q against ΔP.
# The paper's scene (data/scenes/wu2015.toml): ΔP/Q and the section-flux spread against d/R0, and
# Q against ΔP (Stokes linearity). Every run goes
# WINDOWS averaging windows (5 h of particle travel each, see solver/sph/flow_runner.hpp);
# reported: the last window (Q, sections) and the mean and spread of Q(t) over the last LAST
# windows, since the packing, and with it Q, drifts for ≈ 0.1 s (docs/results.md). Writes
# docs/data/sph_funnel_convergence.csv and one Q(t) history per run (every 50 steps) in docs/data/sph_funnel_history/.
# Usage: bench/sph_funnel_convergence.sh [build-dir]   (OMP_NUM_THREADS as you like)
#        CASES="0.3:5 0.2:5" bench/sph_funnel_convergence.sh   (d/R0:ΔP pairs; default below)
#        WALL=linear …   (the scene's wall-velocity; default quadratic, the scene default)
#        OUT=… HIST=…    (other CSV / history folder, e.g. for trials)
set -e
B=${1:-build}
OUT=${OUT:-docs/data/sph_funnel_convergence.csv}
HIST=${HIST:-docs/data/sph_funnel_history}
CASES=${CASES:-"0.3:5 0.2:5 0.15:5 0.15:2.5 0.1:5"}
WINDOWS=${WINDOWS:-8}
WALL=${WALL:-quadratic}
LAST=${LAST:-4}
mkdir -p $HIST
[ -f $OUT ] || echo "d_over_r0,dp_pa,particles,steps,simulated_s,flow_rate_m3_per_s,flow_rate_sem_m3_per_s,fluctuation_pct,resistance_pa_s_per_m3,section_min_m3_per_s,section_max_m3_per_s,spread_pct,sections_m3_per_s,reynolds,mach,sound_speed_raises,dt_limit,peak_speed_m_per_s,windows,q_late_mean_m3_per_s,q_late_sd_pct,resistance_late_pa_s_per_m3,wall_s,wall_velocity" > $OUT
for c in $CASES; do
  d=${c%%:*}; dp=${c##*:}
  json=/tmp/pcrit_flow_$$.json
  hist=$HIST/d${d}_dp${dp}_${WALL}.csv
  $B/pcrit flow --config data/scenes/wu2015.toml --d-over-r0 $d --dp-pa $dp --wall-velocity $WALL --fixed-windows $WINDOWS --json $json --history $hist > /dev/null
  python3 - "$d" "$dp" $json $hist $LAST $WALL >> $OUT <<'PY'
import json, sys
import csv, statistics
d, dp, path, hist, last, wall = sys.argv[1:7]
j = json.load(open(path))
rows = list(csv.DictReader(open(hist)))
t_end = float(rows[-1]["t_s"]); w = j["averaging_window_s"]
late = [float(r["flow_rate_m3_per_s"]) for r in rows if float(r["t_s"]) >= t_end - int(last) * w]
late_mean, late_sd = statistics.mean(late), statistics.pstdev(late)
s = j["section_flow_rates_m3_per_s"]; q = j["flow_rate_m3_per_s"]
print(f'{d},{dp},{j["particles"]},{j["steps"]},{j["simulated_time_s"]:.4e},{q:.6e},{j["flow_rate_sem_m3_per_s"]:.3e},'
      f'{100*j["flow_rate_fluctuation"]:.2f},{j["hydraulic_resistance_pa_s_per_m3"]:.6e},{min(s):.6e},{max(s):.6e},'
      f'{100*(max(s)-min(s))/q:.3f},{" ".join(f"{x:.5e}" for x in s)},{j["reynolds"]:.3e},{j["mach"]:.3e},'
      f'{j["sound_speed_raises"]},{j["dt_limit"]},{j["peak_speed_m_per_s"]:.3e},{j["windows"]}/{last},{late_mean:.6e},{100*late_sd/late_mean:.2f},{dp and float(dp)/late_mean:.6e},{j["wall_s"]:.1f},{wall}')
PY
  rm -f $json
  # Keep every 5th sample (every 50 steps) of the history in docs/data.
  awk 'NR == 1 || NR % 5 == 1' $hist > $HIST/.tmp && mv $HIST/.tmp $hist
  tail -1 $OUT
done
