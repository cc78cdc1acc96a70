#!/bin/sh
cd /tmp/s10
export OMP_NUM_THREADS=1 OMP_WAIT_POLICY=PASSIVE
C="--config /work/main/data/scenes/wu2015.toml --d-over-r0 0.3 --mu-in-pa-s 1.2e-3 --density-scale 7.5 --t-max-s 0.5 --t-um 2.6 --w-um 2.4 --kappa-j 2e-19"
run() { ./sweep_pcrit simulate $C --dp-pa $1 --out N$1 --json N$1.json > N$1.log 2>&1; }
run 12.5 & run 13.0 & wait
run 14.0 & run 14.5 & wait
run 15.0 & run 15.5 & wait
