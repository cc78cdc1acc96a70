# The coupled SPH table's physics and bisection options (docs/results.md, sessions 9–17), in one
# place for bench/sph_table_sweep.sh, bench/sph_table_offnode.sh and bench/sph_table_narrow_sweep.sh:
# a point is only comparable with the table if it runs with the same options. Sourced (POSIX sh),
# from the repository root. SPH_TABLE_PHYSICS is everything but the resolution; the d = 0.3 R0
# table adds --d-over-r0 0.3, the narrow-pore column (w < 2 d at 0.3 R0) --d-over-r0 0.2.
SPH_TABLE_PHYSICS="--config data/scenes/wu2015.toml --method sph --mu-in-pa-s 1.2e-3 \
--density-scale 7.5 --t-max-s 0.5 --tol 0.1 --expand-factor 1.2"
SPH_TABLE_OPTIONS="$SPH_TABLE_PHYSICS --d-over-r0 0.3"
