# SPDX-License-Identifier: GPL-3.0-or-later
# Fig. 1: marginal stability curve Delta_c(xi_x*), WKB and exact NS (both walls), with the DSMC
# (filled) and MD (open) points of `vibrogas paper` and the small-xi asymptotes.
# Usage: gnuplot -c figures/fig01_marginal.gp PAPER_DIR   (reads DIR/data, writes DIR/fig01.png)
if (ARGC < 1) { print "usage: gnuplot -c fig01_marginal.gp PAPER_DIR"; exit status 2 }
dir = ARG1
set terminal pngcairo size 1000,720 enhanced font "sans,12"
set output dir."/fig01.png"
set datafile separator ","
set datafile columnheaders
th = dir."/data/fig01_theory.csv"
pt = dir."/data/fig01_points.csv"
set xrange [0.2:2.2]
set yrange [0:12]
set xlabel "{/Symbol x}_x^*"
set ylabel "{/Symbol D}_c = L_y / L_x"
set grid lc rgb "#dddddd"
set key top right box opaque
set title "Fig. 1: marginal stability curve, theory and simulation"
isdsmc(v) = (strcol(1) eq "dsmc") ? v : NaN
ismd(v) = (strcol(1) eq "md") ? v : NaN
plot th using 1:(column("wkb_vibrating_b")) with lines lw 2.5 lc rgb "#1f4fbf" dt 1 title "WKB vibrating (case b)", \
     th using 1:(column("wkb_vibrating_c")) with lines lw 2.5 lc rgb "#1f4fbf" dt 2 title "WKB vibrating (case c)", \
     th using 1:(column("wkb_thermal")) with lines lw 2 lc rgb "#c03020" dt 3 title "WKB thermal", \
     th using 1:(column("exact_vibrating")) with lines lw 2 lc rgb "#109040" title "exact NS vibrating", \
     th using 1:(column("exact_thermal")) with lines lw 1.5 lc rgb "#e08000" title "exact NS thermal", \
     th using 1:(column("wkb_small_xi")) with lines lw 1 lc rgb "#606060" dt 4 title "1.626/{/Symbol x} (WKB)", \
     th using 1:(column("exact_small_xi")) with lines lw 1 lc rgb "#109040" dt 4 title "{/Symbol p}/{/Symbol x} (exact)", \
     th using 1:(column("lms_quoted")) with lines lw 1 lc rgb "#000000" dt 5 title "1.6/{/Symbol x}^2 (LMS, quoted)", \
     pt using (column("xi")):(isdsmc(column("delta_c"))):(column("err")) with yerrorbars pt 7 ps 1.5 lc rgb "#000000" title "DSMC (10x floor)", \
     pt using (column("xi")):(ismd(column("delta_c"))):(column("err")) with yerrorbars pt 6 ps 1.8 lw 1.5 lc rgb "#000000" title "MD (10x floor)", \
     "+" using (1.015):(2.5):(0.1) every ::0::0 with yerrorbars pt 5 ps 1.2 lc rgb "#a000a0" title "paper DSMC 2.5 {/Symbol \261} 0.1"
