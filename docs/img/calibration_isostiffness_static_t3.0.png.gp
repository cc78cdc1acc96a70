set terminal pngcairo size 900,650 enhanced font 'Sans,11'
set output 'docs/img/calibration_isostiffness_static_t3.0.png'
set datafile separator ','
set key top right
set grid
set logscale y
set xlabel 'narrowest width w [µm]'
set ylabel 'critical pressure ΔP_c [Pa]'
set title 'Iso-stiffness curves at T = 3 µm'
plot 'docs/data/default_table_example/isostiffness_t3.0.csv' using 1:(column(2)) with lines lw 2 lc 1 title 'G_s = 5.3 µN/m', 'docs/data/default_table_example/isostiffness_t3.0.csv' using 1:(column(3)) with lines lw 2 lc 2 title 'G_s = 16 µN/m', 'docs/data/default_table_example/isostiffness_t3.0.csv' using 1:(column(4)) with lines lw 2 lc 3 title 'G_s = 21 µN/m', 'docs/data/default_table_example/isostiffness_t3.0.csv' using 1:(column(5)) with lines lw 2 lc 4 title 'G_s = 53 µN/m'

