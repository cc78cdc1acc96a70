# docs/img/sph_poiseuille_convergence.png: SPH Poiseuille flux error against resolution (bench/sph_poiseuille_convergence.sh).
# Run from the repository root after writing docs/sph_poiseuille_convergence.csv.
set terminal pngcairo size 1000,480
set output 'docs/img/sph_poiseuille_convergence.png'
set datafile separator ','
set logscale xy
set xlabel 'particles across the thickness'
set ylabel '|Q_{SPH}/Q_{exact} - 1| [%]'
set key outside right font ",9"
set xrange [4:25]
set grid
plot "< grep '^plane,linear' docs/sph_poiseuille_convergence.csv" u 3:(abs($4)) w lp pt 7 t 'plane, linear wall', \
     "< grep '^duct,linear' docs/sph_poiseuille_convergence.csv" u 3:(abs($4)) w lp pt 5 t 'duct (2:1), linear wall', \
     "< grep '^plane,quadratic' docs/sph_poiseuille_convergence.csv" u 3:(abs($4)) w lp pt 6 t 'plane, quadratic wall', \
     "< grep '^duct,quadratic' docs/sph_poiseuille_convergence.csv" u 3:(abs($4)) w lp pt 4 t 'duct (2:1), quadratic wall', \
     "< grep '^duct_disordered,linear' docs/sph_poiseuille_convergence.csv" u 3:(abs($4)) w lp pt 9 dt 3 t 'duct, disordered, linear (slow)', \
     "< grep '^duct_disordered,quadratic' docs/sph_poiseuille_convergence.csv" u 3:(abs($4)) w lp pt 8 dt 3 t 'duct, disordered, quadratic (slow)', \
     3 w l dt 2 lc rgb 'gray' t 'target at 10 across (3 %)'
