# Q(t) of the cell-free funnel runs of bench/sph_funnel_convergence.sh (ΔP = 5 Pa): session 6
# (δ-SPH; quadratic wall, and linear at d = 0.3 R0) against session 5 (no density diffusion, linear wall).
set terminal pngcairo size 900,600
set output 'docs/img/sph_funnel_history.png'
set datafile separator ','
set xlabel 't [ms]'
set ylabel 'Q [10^{-15} m^3/s]'
set key below maxrows 3
set grid
set yrange [1.2:2.0]
H = 'docs/data/sph_funnel_history/'
H5 = 'docs/data/sph_funnel_history_session5/'
plot H.'d0.3_dp5_quadratic.csv' u ($1*1e3):($2*1e15) w l lw 1.5 lc 1 t 'd = 0.3 R0, quadratic', \
     H.'d0.2_dp5_quadratic.csv' u ($1*1e3):($2*1e15) w l lw 1.5 lc 2 t 'd = 0.2 R0, quadratic', \
     H.'d0.15_dp5_quadratic.csv' u ($1*1e3):($2*1e15) w l lw 1.5 lc 3 t 'd = 0.15 R0, quadratic', \
     H.'d0.3_dp5_linear.csv' u ($1*1e3):($2*1e15) w l lc 4 t 'd = 0.3 R0, linear', \
     H5.'d0.3_dp5.csv' u ($1*1e3):($2*1e15) w l dt 3 lc 1 t 'session 5 (linear, no δ-SPH): 0.3 R0', \
     H5.'d0.2_dp5.csv' u ($1*1e3):($2*1e15) w l dt 3 lc 2 t '… 0.2 R0', \
     H5.'d0.15_dp5.csv' u ($1*1e3):($2*1e15) w l dt 3 lc 3 t '… 0.15 R0', \
     1.608 w l dt 2 lc rgb 'gray' t 'lubrication (no entry/exit losses)'
