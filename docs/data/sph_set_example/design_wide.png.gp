set terminal pngcairo size 900,650 enhanced font 'Sans,11'
set output 'docs/data/sph_set_example/design_wide.png'
set cbrange [5.67054:6.73821]
set key bottom right opaque
set view map
set pm3d map
set palette rgbformulae 33,13,10
set xlabel 'channel thickness T [µm]'
set ylabel 'narrowest width w [µm]'
set cblabel 'separation S'
set title 'Separation of G_s = 5.3 vs 16 µN/m (CV 0.1, step 0.3 Pa); grey: stiff μ+2σ > 30 Pa or censored'
set xrange [2.6:4]
set yrange [2.4:3.2]
splot 'docs/data/sph_set_example/design_wide.png.dat' using 1:2:($4 > 0 ? $3 : 1/0) with pm3d notitle, '' using 1:2:($4 > 0 ? 1/0 : 5.67054) with points pt 5 ps 0.5 lc rgb 'grey' notitle, '-' using 1:2:3 with points pt 3 ps 3 lw 3 lc rgb 'black' title 'optimum'
2.62046 2.9872 6.74258
e

