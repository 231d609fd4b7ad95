# SPDX-License-Identifier: GPL-3.0-or-later
# Measured q = 1 rates against the linearized NS ones (docs/stability.md 8): left, alpha = 0.95,
# L_x = 10 lambda_bar, damping and growth; right, the growth rates at the same xi* = 1.0221 for
# five (alpha, L_x) pairs, minus the NS rate of the same box.
# Usage: gnuplot -c figures/rates_dsmc.gp DATA_DIR OUT.png   (DATA_DIR = docs/data/rates)
if (ARGC < 2) { print "usage: gnuplot -c rates_dsmc.gp DATA_DIR OUT.png"; exit status 2 }
dir = ARG1
set terminal pngcairo size 1300,560 enhanced font "sans,12"
set output ARG2
set datafile separator ","
set datafile columnheaders
set multiplot layout 1,2
set grid lc rgb "#dddddd"
set xzeroaxis lt 1 lc rgb "#808080"
set xlabel "{/Symbol D} = L_y / L_x"
set ylabel "q = 1 rate s  (v_b / {/Symbol l})"
set key top left box opaque
set title "{/Symbol a} = 0.95, L_x = 10 {/Symbol l} ({/Symbol x}_x^* = 1.022)"
set xrange [1.4:5.2]
set yrange [-0.06:0.03]
set arrow 1 from 2.916,-0.06 to 2.916,0.03 nohead dt 3 lc rgb "#109040"
plot dir."/theory_a0.95.csv" using 2:5 with lines lw 2 lc rgb "#109040" title "linearized NS (zero 2.916)", \
     dir."/merged_a0.95.csv" using 1:($1 < 2.5 ? $2 : 1/0):3 with yerrorbars pt 5 ps 1.1 lc rgb "#1f4fbf" title "DSMC damping (autocorrelation)", \
     dir."/merged_a0.95.csv" using 1:($1 >= 2.5 ? $2 : 1/0):3 with yerrorbars pt 7 ps 1.1 lc rgb "#c03020" title "DSMC growth from the reference state"
unset arrow 1
set title "growth at {/Symbol x}_x^* = 1.022: DSMC minus linearized NS"
set ylabel "s_{DSMC} - s_{NS}  (v_b / {/Symbol l})"
set xrange [2.8:4.4]
set yrange [-0.005:0.02]
set key top right box opaque
plot dir."/knudsen_gap.csv" using ($1-0.02):($2 == 0.90 ? $3 : 1/0):4 with yerrorbars pt 7 lc rgb "#c03020" title "{/Symbol a} = 0.90, L_x = 6.90 {/Symbol l}", \
     dir."/knudsen_gap.csv" using 1:($2 == 0.95 ? $3 : 1/0):4 with yerrorbars pt 5 lc rgb "#000000" title "{/Symbol a} = 0.95, L_x = 10.0 {/Symbol l}", \
     dir."/knudsen_gap.csv" using ($1+0.02):($2 == 0.97 ? $3 : 1/0):4 with yerrorbars pt 9 lc rgb "#1f4fbf" title "{/Symbol a} = 0.97, L_x = 13.1 {/Symbol l}", \
     dir."/knudsen_gap.csv" using ($1+0.04):($2 == 0.98 ? $3 : 1/0):4 with yerrorbars pt 11 lc rgb "#109040" title "{/Symbol a} = 0.98, L_x = 16.1 {/Symbol l}", \
     dir."/knudsen_gap.csv" using ($1+0.06):($2 == 0.99 ? $3 : 1/0):4 with yerrorbars pt 13 lc rgb "#a000a0" title "{/Symbol a} = 0.99, L_x = 22.9 {/Symbol l}"
unset multiplot
