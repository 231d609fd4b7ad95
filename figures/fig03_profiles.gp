# SPDX-License-Identifier: GPL-3.0-or-later
# Fig. 3: n/n_bar vs y at x = Lx/4, Lx/2, 3Lx/4 and the last bin (x = 0.975 Lx), with the NS reference.
# Usage: gnuplot -c figures/fig03_profiles.gp PAPER_DIR   (reads DIR/data/fig03_profiles.csv)
if (ARGC < 1) { print "usage: gnuplot -c fig03_profiles.gp PAPER_DIR"; exit status 2 }
dir = ARG1
set terminal pngcairo size 900,640 enhanced font "sans,12"
set output dir."/fig03.png"
set datafile separator ","
set datafile columnheaders
f = dir."/data/fig03_profiles.csv"
set xlabel "y / {/Symbol l}_{bar}"
set ylabel "n / n_{bar}"
set grid lc rgb "#dddddd"
set key outside right
set title "Fig. 3: DSMC n/n_{bar} vs y, {/Symbol D}=2 (lines: NS reference n_R/n_{bar})"
plot f using 1:2 with linespoints pt 7 ps 0.6 lc rgb "#1f4fbf" title "x = L_x/4", \
     f using 1:6 with lines dt 2 lc rgb "#1f4fbf" notitle, \
     f using 1:3 with linespoints pt 7 ps 0.6 lc rgb "#109040" title "x = L_x/2", \
     f using 1:7 with lines dt 2 lc rgb "#109040" notitle, \
     f using 1:4 with linespoints pt 7 ps 0.6 lc rgb "#e08000" title "x = 3L_x/4", \
     f using 1:8 with lines dt 2 lc rgb "#e08000" notitle, \
     f using 1:5 with linespoints pt 7 ps 0.6 lc rgb "#c03020" title "x = 0.975 L_x", \
     f using 1:9 with lines dt 2 lc rgb "#c03020" notitle
