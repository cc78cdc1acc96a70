set terminal pngcairo size 900,650 enhanced font 'Sans,11'
set output 'docs/img/calibration_design_static_ring.png'
set cbrange [4.4183:6.58493]
set key bottom right opaque
set view map
set pm3d map
set palette rgbformulae 33,13,10
set xlabel 'channel thickness T [µm]'
set ylabel 'narrowest width w [µm]'
set cblabel 'separation S'
set title 'Separation of G_s = 5.3 vs 16 µN/m (CV 0.1, step 0.3 Pa); grey: stiff μ+2σ > 30 Pa or censored'
set xrange [2.6:4.2]
set yrange [1.5:3.4]
splot 'docs/img/calibration_design_static_ring.png.dat' using 1:2:($4 > 0 ? $3 : 1/0) with pm3d notitle, '' using 1:2:($4 > 0 ? 1/0 : 4.4183) with points pt 5 ps 0.5 lc rgb 'grey' notitle, '-' using 1:2:3 with points pt 3 ps 3 lw 3 lc rgb 'black' title 'optimum'
4.2 1.81144 6.59303
e

