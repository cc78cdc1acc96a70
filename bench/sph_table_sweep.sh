#!/bin/sh
# The coupled SPH ΔP_c table at d = 0.3 R0, as a resumable sweep (one κ slice per process).
# docs/results.md, "A coupled SPH ΔP_c table at d = 0.3 R0: how it is run". Resumable: every run is
# stored in the database, so rerunning the same command after an interruption repeats nothing — but
# only with a binary built from the same sources (the cache key holds their hash; data/sweeps/README.md).
# First pressures: the quasi-static d = 0.3 R0 table × 0.85 for a slice's first point, then × the
# coupled/quasi-static ratio of the nearest point finished so far (--dp-guess-learn; the ratio runs
# 0.6–1.2 over the table's first points).
# Fluid springs: the default k = max(10 ΔP, 75 G_s/R0) d. With 10 ΔP d alone, points whose lowest
# run is a long blocked one at low ΔP blew up; uniformly stiffer springs moved the narrow pore's
# ΔP_c (docs/results.md).
# --undecided-retries 1: the configuration the stored table was built with (the current default is
# 3); its slow points are rerun with 2 (data/sweeps/README.md).
# --tol 0.1: ΔP_c is the final bracket's midpoint, the bracket no finer than the threshold band
# (± 3.6 % at T 2.6, w 2.4 µm; docs/model.md).
# Usage: [PCRIT=path/to/pcrit] [DB=…] bench/sph_table_sweep.sh KAPPA_LIST TAG [extra sweep options]
#   e.g. bench/sph_table_sweep.sh 2e-19 k2     (one process per κ slice; two fit on two cores)
#   the whole grid, for the table, once every point is stored:
#   bench/sph_table_sweep.sh 0.5e-19,2e-19,8e-19 all --surrogate-table data/surrogate/sph_d03.csv
set -eu
cd "$(dirname "$0")/.."
PCRIT=${PCRIT:-build/pcrit}
DB=${DB:-data/sweeps/sph_d03.sqlite}
kappa=$1
tag=$2
shift 2
mkdir -p "$(dirname "$DB")" build/sph_table
. bench/sph_table_options.sh
sph_table_sweep 0.3 --undecided-retries 1 \
  --dp-guess-table data/surrogate/quasi_static_d03.csv --dp-guess-scale 0.85 --dp-guess-learn \
  --grid "kappa_j=$kappa t_um=2.6,3.3,4.0 w_um=2.4,2.8,3.2" --db "$DB" \
  --csv build/sph_table/sph_$tag.csv --json build/sph_table/sph_$tag.json "$@"
