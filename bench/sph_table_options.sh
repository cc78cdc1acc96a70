# The coupled SPH ΔP_c table's physics and bisection options, sourced by the sph_table_*.sh scripts.
# In one place for bench/sph_table_sweep.sh, bench/sph_table_offnode.sh and
# bench/sph_table_narrow_sweep.sh: a point is only comparable with the table if it runs with the same
# options (why each has its value: docs/results.md, "A coupled SPH ΔP_c table at d = 0.3 R0: how it
# is run"). Sourced (POSIX sh), from the repository root. SPH_TABLE_PHYSICS is everything but the resolution: the d = 0.3 R0
# table runs at 0.3, the narrow-pore column (w < 2 d at 0.3 R0) at 0.2.
SPH_TABLE_PHYSICS="--config data/scenes/wu2015.toml --method sph --mu-in-pa-s 1.2e-3 \
--density-scale 7.5 --t-max-s 0.5 --tol 0.1 --expand-factor 1.2"

# sph_table_sweep D_OVER_R0 [sweep options]: `$PCRIT sweep` with the table's options at that
# resolution, one thread unless OMP_NUM_THREADS says otherwise (one process per core).
sph_table_sweep() {
  d_over_r0=$1
  shift
  # shellcheck disable=SC2086  # SPH_TABLE_PHYSICS is a word list
  OMP_NUM_THREADS=${OMP_NUM_THREADS:-1} OMP_WAIT_POLICY=PASSIVE "$PCRIT" sweep $SPH_TABLE_PHYSICS \
    --d-over-r0 "$d_over_r0" "$@"
}
