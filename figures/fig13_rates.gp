# SPDX-License-Identifier: GPL-3.0-or-later
# Extra figure (docs/stability.md 7-8): q = 1 growth/damping rate against Delta, alpha = 0.95,
# L_x = 10 lambda_bar: the linearized hydrodynamics (wall power v_b dp and v_b dP_xx) and the
# DSMC rates (growth from the reference state through |f1| = 0.2, or autocorrelation damping).
# Usage: gnuplot -c figures/fig13_rates.gp PAPER_DIR
if (ARGC < 1) { print "usage: gnuplot -c fig13_rates.gp PAPER_DIR"; exit status 2 }
dir = ARG1
set terminal pngcairo size 900,640 enhanced font "sans,12"
set output dir."/fig13.png"
set datafile separator ","
set datafile columnheaders
t = dir."/data/fig13_rates_theory.csv"
m = dir."/data/fig13_rates_dsmc.csv"
c = dir."/data/fig13_rates_cases.csv"
set xlabel "{/Symbol D} = L_y / L_x"
set ylabel "q = 1 rate s  (v_b / {/Symbol l})"
set grid lc rgb "#dddddd"
set key bottom right box opaque
set xrange [1.4:5.3]
set yrange [-0.08:0.04]
set title "Growth and damping of the transversal mode, {/Symbol a} = 0.95, L_x = 10 {/Symbol l}"
set xzeroaxis lt 1 lc rgb "#808080"
plot t using 1:2 with lines lw 2 lc rgb "#109040" title "linearized NS (wall power v_b {/Symbol d}p)", \
     t using 1:3 with lines lw 1.5 dt 2 lc rgb "#109040" title "linearized NS (v_b {/Symbol d}P_{xx})", \
     c using 1:(strcol(2) eq "growth" ? $3 : 1/0) with points pt 6 ps 0.6 lc rgb "#c03020" title "DSMC runs: growth", \
     c using 1:(strcol(2) eq "damping" ? $3 : 1/0) with points pt 4 ps 0.6 lc rgb "#1f4fbf" title "DSMC runs: damping", \
     m using 1:2:3 with yerrorbars pt 7 ps 1.2 lc rgb "#000000" title "DSMC mean over seeds"
