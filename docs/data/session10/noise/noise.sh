#!/bin/sh
# Threshold noise: T2.6 w2.4 κ2e-19, default springs (with the ramp), pressures ±0.3 % around 13.54 Pa.
cd /tmp/s10
export OMP_NUM_THREADS=1 OMP_WAIT_POLICY=PASSIVE
C="--config /work/main/data/scenes/wu2015.toml --d-over-r0 0.3 --mu-in-pa-s 1.2e-3 --density-scale 7.5 --t-max-s 0.5 --t-um 2.6 --w-um 2.4 --kappa-j 2e-19"
run() { ./sweep_pcrit simulate $C --dp-pa $1 --out N$1 --json N$1.json > N$1.log 2>&1; }
run 13.50 & run 13.53 & wait
run 13.55 & run 13.58 & wait
for p in 13.50 13.53 13.54 13.55 13.58; do f=N$p.log; [ $p = 13.54 ] && f=R10b.log; echo "$p: $(grep -h outcome $f | cut -c1-120)"; done
