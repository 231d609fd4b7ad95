# SPDX-License-Identifier: GPL-3.0-or-later
# Fig. 6: rho_x(y) (Eq. 4.1) at the bin columns in [3Lx/4, Lx], DSMC Delta = 2.65, and their mean rho_bar.
# Usage: gnuplot -c figures/fig06_rhox.gp PAPER_DIR   (reads DIR/data/fig06_rhox.csv)
if (ARGC < 1) { print "usage: gnuplot -c fig06_rhox.gp PAPER_DIR"; exit status 2 }
dir = ARG1
set terminal pngcairo size 900,640 enhanced font "sans,12"
set output dir."/fig06.png"
set datafile separator ","
set datafile columnheaders
f = dir."/data/fig06_rhox.csv"
set xlabel "y / {/Symbol l}_{bar}"
set ylabel "{/Symbol r}_x(y)"
set grid lc rgb "#dddddd"
set key outside right
set title "Fig. 6: {/Symbol r}_x(y), DSMC {/Symbol a}=0.95, L_x=10{/Symbol l}_{bar}, {/Symbol D}=2.65"
stats f using 0 nooutput
ncol = STATS_columns
plot for [i=3:ncol] f using 1:i with linespoints pt 7 ps 0.5 title columnheader(i), \
     f using 1:2 with lines lw 3 lc rgb "#000000" title "mean {/Symbol r}_{bar}(y)"
