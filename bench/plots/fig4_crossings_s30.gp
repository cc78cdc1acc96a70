# The fine 12.3 Pa pass (twice the paper's 6 Pa; T 3, w 2.4 µm, G_s 5 µN/m, μ_in = μ_out) of session 30
# beside session 25's, and the number of fluid particles on the wrong side of the membrane at each
# sample (right axis; session 30's runs at both resolutions). docs/results.md, session 30.
# Run from the repository root: gnuplot bench/plots/fig4_crossings_s30.gp
set terminal pngcairo size 1000,640
set output "docs/img/fig4_crossings_s30.png"
set datafile separator ","
set xlabel "t [s]"; set ylabel "x_c [µm]"; set y2label "wrong-side fluid particles at the sample"
set title "12.3 Pa at d = 0.15 R0: x_c(t) (tip at 24 µm, dashed) and the crossing count"
set key left top
set xrange [0:0.7]; set yrange [5:30]; set y2range [0:5]
set ytics nomirror; set y2tics 1
set arrow from graph 0, first 24 to graph 1, first 24 nohead dt 2
plot "docs/data/fig4_d0.15_s25_dp12.3_w100.csv" using 1:2 skip 1 with lines lw 2 lc rgb "#ff9896" title "x_c, session 25 (density scale 34.1463)", \
     "docs/data/fig4_d0.15_s30_dp12.3.csv" using 1:2 skip 1 with lines lw 2 lc rgb "#d62728" title "x_c, session 30 (34.15)", \
     "docs/data/fig4_d0.15_s30_dp12.3.csv" using 1:13 skip 1 axes x1y2 with steps lw 1 lc rgb "#1f77b4" title "crossings, d = 0.15 R0, 12.3 Pa", \
     "docs/data/fig4_d0.3_s30_dp12.csv" using 1:13 skip 1 axes x1y2 with steps lw 1 dt 2 lc rgb "#2ca02c" title "crossings, d = 0.3 R0, 12 Pa", \
     "docs/data/fig4_d0.3_s30_dp12_muin6.csv" using 1:13 skip 1 axes x1y2 with steps lw 1 dt 3 lc rgb "#9467bd" title "crossings, d = 0.3 R0, 12 Pa, μ_{in} 6 mPa·s"
