# SPDX-License-Identifier: GPL-3.0-or-later
# Fig. 7: |f1| vs Delta (DSMC, alpha = 0.95, Lx = 10 lambda_bar) with error bars, the noise floor and 10x floor.
# Usage: gnuplot -c figures/fig07_f1.gp PAPER_DIR   (reads DIR/data/fig07_f1.csv = sweep.csv)
if (ARGC < 1) { print "usage: gnuplot -c fig07_f1.gp PAPER_DIR"; exit status 2 }
dir = ARG1
set terminal pngcairo size 900,640 enhanced font "sans,12"
set output dir."/fig07.png"
set datafile separator ","
set datafile columnheaders
f = dir."/data/fig07_f1.csv"
set logscale y
set format y "10^{%L}"
set xlabel "{/Symbol D}"
set ylabel "|f_1|"
set grid lc rgb "#dddddd"
set key top left box opaque
set title "Fig. 7: order parameter |f_1|, DSMC {/Symbol a}=0.95, L_x=10{/Symbol l}_{bar}"
set arrow from 2.525, graph 0 to 2.525, graph 1 nohead dt 2 lc rgb "#1f4fbf"
set arrow from 2.916, graph 0 to 2.916, graph 1 nohead dt 2 lc rgb "#109040"
set label "WKB" at 2.525, graph 0.95 right offset -0.5,0 tc rgb "#1f4fbf"
set label "exact NS" at 2.916, graph 0.95 left offset 0.5,0 tc rgb "#109040"
plot f using 1:2:3 with yerrorlines pt 7 lc rgb "#000000" title "|f_1| (DSMC)", \
     f using 1:4 with linespoints pt 1 lc rgb "#808080" title "noise floor", \
     f using 1:(10*column(4)) with lines dt 3 lc rgb "#c03020" title "10 x floor"
