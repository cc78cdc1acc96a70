#!/bin/sh
# One coupled SPH ΔP_c point between the table's nodes, for the surrogate's interpolation error.
# The error at the table's own spacing (docs/results.md). The table's options
# (bench/sph_table_options.sh) and its binary (src dd283867e501, data/sweeps/README.md), a point
# between the nodes, stored in its own database so that `pcrit table` on the table's database never
# sees it. First pressure: the surrogate's prediction.
# Usage: PCRIT=<binary of src dd283867e501> bench/sph_table_offnode.sh T_UM W_UM KAPPA_J DP_GUESS_PA
# The narrow-pore column (d = 0.2 R0, its binary src 9484c4d91f78):
#   D=0.2 DB=data/sweeps/sph_d02_narrow_offnode.sqlite PCRIT=… bench/sph_table_offnode.sh …
set -eu
cd "$(dirname "$0")/.."
PCRIT=${PCRIT:-build/pcrit}
DB=${DB:-data/sweeps/sph_d03_offnode.sqlite}
D=${D:-0.3}
t=$1 w=$2 kappa=$3 guess=$4
mkdir -p build/sph_table
. bench/sph_table_options.sh
sph_table_sweep "$D" --undecided-retries 2 \
  --dp-guess-pa "$guess" --grid "kappa_j=$kappa t_um=$t w_um=$w" --db "$DB" \
  --csv "build/sph_table/offnode_d${D}_T${t}_w${w}_k${kappa}.csv" --json "build/sph_table/offnode_d${D}_T${t}_w${w}_k${kappa}.json"
