#!/bin/sh
# The narrow-pore column of the coupled SPH ΔP_c table (w 1.7 and 2.0 µm at d = 0.2 R0), as a sweep.
# These widths d = 0.3 R0 cannot resolve (w ≥ 2 d = 2.34 µm); the table's other options
# (docs/results.md). Resumable like bench/sph_table_sweep.sh: every run is stored in the database,
# so rerunning the same command after an interruption repeats nothing, with a binary built from the
# same sources (data/sweeps/README.md says which).
# First pressures: the quasi-static d = 0.2 R0 table × 0.85, then × the coupled/quasi-static
# ratio of the nearest point finished so far (--dp-guess-learn).
# --undecided-retries 2: a run that is still creeping at t_max goes on to 2 × and 3 × t_max.
# Usage: [PCRIT=path/to/pcrit] [DB=…] [W=…] bench/sph_table_narrow_sweep.sh KAPPA_LIST T_LIST TAG [extra sweep options]
#   e.g. bench/sph_table_narrow_sweep.sh 2e-19 2.6,3.3,4.0 k2   (one process per core)
#   W (default 1.7,2.0) picks the widths, e.g. W=2.0 to finish the w 2.0 µm row first.
set -eu
cd "$(dirname "$0")/.."
PCRIT=${PCRIT:-build/pcrit}
DB=${DB:-data/sweeps/sph_d02_narrow.sqlite}
W=${W:-1.7,2.0}
kappa=$1
t_list=$2
tag=$3
shift 3
mkdir -p "$(dirname "$DB")" build/sph_table
. bench/sph_table_options.sh
sph_table_sweep 0.2 --undecided-retries 2 \
  --dp-guess-table data/surrogate/quasi_static_d02.csv --dp-guess-scale 0.85 --dp-guess-learn \
  --grid "kappa_j=$kappa t_um=$t_list w_um=$W" --db "$DB" \
  --csv build/sph_table/narrow_$tag.csv --json build/sph_table/narrow_$tag.json "$@"
