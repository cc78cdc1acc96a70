# Q(t) of the cell-free funnel runs of bench/sph_funnel_convergence.sh (ΔP = 5 Pa, quadratic wall):
# session 7 (one pass over the pairs, ∇ρ of δ-SPH lagged one evaluation; with d = 0.1 R0) against
# session 6 (∇ρ in its own pass), dotted.
set terminal pngcairo size 900,600
set output 'docs/img/sph_funnel_history.png'
set datafile separator ','
set xlabel 't [ms]'
set ylabel 'Q [10^{-15} m^3/s]'
set key below maxrows 3
set grid
set yrange [1.1:1.9]
H = 'docs/data/sph_funnel_history/'
H6 = 'docs/data/sph_funnel_history_session6/'
plot H.'d0.3_dp5_quadratic.csv' u ($1*1e3):($2*1e15) w l lw 1.5 lc 1 t 'd = 0.3 R0', \
     H.'d0.2_dp5_quadratic.csv' u ($1*1e3):($2*1e15) w l lw 1.5 lc 2 t 'd = 0.2 R0', \
     H.'d0.15_dp5_quadratic.csv' u ($1*1e3):($2*1e15) w l lw 1.5 lc 3 t 'd = 0.15 R0', \
     H.'d0.1_dp5_quadratic.csv' u ($1*1e3):($2*1e15) w l lw 1.5 lc 4 t 'd = 0.1 R0', \
     H6.'d0.3_dp5_quadratic.csv' u ($1*1e3):($2*1e15) w l dt 3 lc 1 t 'session 6: 0.3 R0', \
     H6.'d0.2_dp5_quadratic.csv' u ($1*1e3):($2*1e15) w l dt 3 lc 2 t '… 0.2 R0', \
     H6.'d0.15_dp5_quadratic.csv' u ($1*1e3):($2*1e15) w l dt 3 lc 3 t '… 0.15 R0', \
     1.608 w l dt 2 lc rgb 'gray' t 'lubrication (no entry/exit losses)'
