# SPDX-License-Identifier: GPL-3.0-or-later
# Extra figure (docs/stability.md): x-profile of the q = 1 density modulation, exact neutral mode phi/cosh^2(xi*-xi)
# vs f1 of each bin column of the DSMC Delta = 2.65 field, both normalised to their value next to x = Lx.
# Usage: gnuplot -c figures/fig12_mode_shape.gp PAPER_DIR
if (ARGC < 1) { print "usage: gnuplot -c fig12_mode_shape.gp PAPER_DIR"; exit status 2 }
dir = ARG1
set terminal pngcairo size 900,640 enhanced font "sans,12"
set output dir."/fig12.png"
set datafile separator ","
set datafile columnheaders
t = dir."/data/fig12_mode_theory.csv"
m = dir."/data/fig12_mode_dsmc.csv"
stats m using 2 nooutput
last = STATS_max > -STATS_min ? STATS_max : STATS_min
stats m using 2 every ::STATS_records-1::STATS_records-1 nooutput
lastv = STATS_max
set xlabel "x / L_x"
set ylabel "{/Symbol r} amplitude / value at the last column"
set grid lc rgb "#dddddd"
set key top left box opaque
set title "Mode shape of the transversal modulation, {/Symbol x}_x^* = 1.022"
tlast = real(system("tail -n 2 '".t."' | head -n 1 | cut -d, -f2"))
plot t using 1:($2/tlast) with lines lw 2 lc rgb "#109040" title "exact NS neutral mode (normalised at x = 0.975 L_x)", \
     m using 1:($2/lastv) with linespoints pt 7 lc rgb "#000000" title "DSMC f_1 per column, {/Symbol D} = 2.65"
