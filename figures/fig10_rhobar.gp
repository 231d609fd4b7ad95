# SPDX-License-Identifier: GPL-3.0-or-later
# Fig. 10: rho_bar(y) (MD, nu = 0.01, alpha = 0.925, Lx = 100 sigma) for every Delta of the series, vs y/Ly.
# Usage: gnuplot -c figures/fig10_rhobar.gp PAPER_DIR   (reads DIR/data/fig10_rhobar.csv: delta,y,y_over_ly,rho_bar)
if (ARGC < 1) { print "usage: gnuplot -c fig10_rhobar.gp PAPER_DIR"; exit status 2 }
dir = ARG1
set terminal pngcairo size 900,640 enhanced font "sans,12"
set output dir."/fig10.png"
set datafile separator ","
set datafile columnheaders
f = dir."/data/fig10_rhobar.csv"
set xlabel "y / L_y"
set ylabel "{/Symbol r}_{bar}(y)"
set grid lc rgb "#dddddd"
set key outside right title "{/Symbol D}"
set title "Fig. 10: MD {/Symbol r}_{bar}(y), {/Symbol n}=0.01, {/Symbol a}=0.925, L_x=100{/Symbol s}"
stats f using 1 nooutput
# the distinct Delta values, in file order
ds = ""
last = -1
do for [i=0:STATS_records-1] {
  stats f using 1 every ::i::i nooutput
  if (STATS_min != last) { ds = ds.sprintf(" %g", STATS_min); last = STATS_min }
}
plot for [d in ds] f using 3:((abs(column(1) - real(d)) < 1e-9) ? column(4) : NaN) with lines lw 2 title d
