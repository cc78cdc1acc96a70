#!/bin/sh
# Outcome of single coupled runs at a list of pressures: the band where passed and blocked mix near ΔP_c.
# Two runs at a time on one thread each (docs/results.md, "Threshold noise: one run does not decide
# near ΔP_c").
# Usage: [PCRIT=build/pcrit] [OUT=build/threshold_band] [T_UM=2.6] [W_UM=2.4] [KAPPA_J=2e-19] \
#          bench/threshold_band.sh P1 P2 … [-- extra simulate options]
#   The scene is (default) the narrow pore T = 2.6, w = 2.4 µm, κ = 2e-19 J at the SPH table's settings (d = 0.3 R0);
#   options after `--` are added (ones it does not set itself). Each run's summary is OUT/dpP.json; one line per pressure at the end.
set -eu
cd "$(dirname "$0")/.."
PCRIT=${PCRIT:-build/pcrit}
OUT=${OUT:-build/threshold_band}
T_UM=${T_UM:-2.6}
W_UM=${W_UM:-2.4}
KAPPA_J=${KAPPA_J:-2e-19}
pressures=""
while [ $# -gt 0 ] && [ "$1" != "--" ]; do pressures="$pressures $1"; shift; done
[ $# -gt 0 ] && shift
mkdir -p "$OUT"
run() {
  dp=$1
  shift
  OMP_NUM_THREADS=1 OMP_WAIT_POLICY=PASSIVE "$PCRIT" simulate --config data/scenes/wu2015.toml --d-over-r0 0.3 \
    --mu-in-pa-s 1.2e-3 --density-scale 7.5 --t-max-s 0.5 --undecided-retries 0 --t-um "$T_UM" --w-um "$W_UM" --kappa-j "$KAPPA_J" --dp-pa "$dp" "$@" \
    --out "$OUT/dp$dp" --json "$OUT/dp$dp.json" > "$OUT/dp$dp.log" 2>&1 || true
}
n=0
for p in $pressures; do
  run "$p" "$@" &
  n=$((n + 1))
  [ $((n % 2)) -ne 0 ] || wait
done
wait
for p in $pressures; do echo "$p Pa: $(grep -h 'outcome\|numerical failure\|error' "$OUT/dp$p.log" | cut -c1-100)"; done
