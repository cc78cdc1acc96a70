# The coupled SPH table's physics and bisection options (d = 0.3 R0; docs/results.md, sessions 9–16), in one
# place for bench/sph_table_sweep.sh and bench/sph_table_offnode.sh: a point between the nodes is only
# comparable with the table if it runs with the same options. Sourced (POSIX sh), from the repository root.
SPH_TABLE_OPTIONS="--config data/scenes/wu2015.toml --method sph --d-over-r0 0.3 --mu-in-pa-s 1.2e-3 \
--density-scale 7.5 --t-max-s 0.5 --tol 0.1 --expand-factor 1.2"
