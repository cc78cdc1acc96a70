set terminal pngcairo size 900,650 enhanced font 'Sans,11'
set output 'docs/img/calibration_fit_static.png'
set grid
set key top left box opaque font ',9'
set logscale xy
set size square
set xlabel 'measured ΔP_c [Pa] (error bars: σ)'
set ylabel 'fitted ΔP_c [Pa]'
set title 'Data against the fitted surrogate model (filled) and Young–Laplace (open)'
plot x with lines lc rgb 'black' dt 2 title 'parity', 'docs/img/calibration_fit_static.png.dat' index 0 using 3:5:4 with xerrorbars lc 1 pt 5 ps 0.8 title 'healthy: surrogate G_s = 5.4 µN/m', '' index 0 using 3:6 with points lc 1 pt 4 ps 1.0 title 'healthy: Young–Laplace T_c = 4.55 µN/m', 'docs/img/calibration_fit_static.png.dat' index 1 using 3:5:4 with xerrorbars lc 2 pt 5 ps 0.8 title 'ring: surrogate G_s = 15.7 µN/m', '' index 1 using 3:6 with points lc 2 pt 4 ps 1.0 title 'ring: Young–Laplace T_c = 9.25 µN/m', 'docs/img/calibration_fit_static.png.dat' index 2 using 3:5:4 with xerrorbars lc 3 pt 5 ps 0.8 title 'trophozoite: surrogate G_s = 20.8 µN/m', '' index 2 using 3:6 with points lc 3 pt 4 ps 1.0 title 'trophozoite: Young–Laplace T_c = 13 µN/m', 'docs/img/calibration_fit_static.png.dat' index 3 using 3:5:4 with xerrorbars lc 4 pt 5 ps 0.8 title 'schizont: surrogate G_s = 53.9 µN/m', '' index 3 using 3:6 with points lc 4 pt 4 ps 1.0 title 'schizont: Young–Laplace T_c = 33.1 µN/m'

