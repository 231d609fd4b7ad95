# SPDX-License-Identifier: GPL-3.0-or-later
# Extra figure: MD |f1| vs Delta at nu = 0.01 (xi_x* = 0.457) and nu = 0.00617 (xi_x* = 0.281), docs/theory.md,
# with the WKB and exact NS thresholds of each.
# Usage: gnuplot -c figures/fig11_md_f1.gp PAPER_DIR   (reads DIR/data/fig11_md_f1_nu*.csv; a missing file is skipped)
if (ARGC < 1) { print "usage: gnuplot -c fig11_md_f1.gp PAPER_DIR"; exit status 2 }
dir = ARG1
set terminal pngcairo size 900,640 enhanced font "sans,12"
set output dir."/fig11.png"
set datafile separator ","
set datafile columnheaders
a = dir."/data/fig11_md_f1_nu0.01.csv"
b = dir."/data/fig11_md_f1_nu0.00617.csv"
set logscale y
set format y "10^{%L}"
set xlabel "{/Symbol D}"
set ylabel "|f_1|"
set grid lc rgb "#dddddd"
set key top left box opaque
set title "MD |f_1| vs {/Symbol D}, {/Symbol a}=0.925, L_x=100{/Symbol s}"
set arrow from 4.156, graph 0 to 4.156, graph 1 nohead dt 2 lc rgb "#1f4fbf"
set arrow from 6.861, graph 0 to 6.861, graph 1 nohead dt 2 lc rgb "#1f4fbf"
set arrow from 6.16, graph 0 to 6.16, graph 1 nohead dt 3 lc rgb "#c03020"
set arrow from 11.18, graph 0 to 11.18, graph 1 nohead dt 3 lc rgb "#c03020"
set label "WKB/exact {/Symbol x}=0.457" at 4.2, graph 0.05 tc rgb "#1f4fbf"
set label "WKB/exact {/Symbol x}=0.281" at 6.2, graph 0.10 tc rgb "#c03020"
have_b = system("test -f '".b."' && echo 1 || echo 0") + 0
if (have_b) {
plot a using 1:2:3 with yerrorlines pt 7 lc rgb "#1f4fbf" title "{/Symbol n} = 0.01 ({/Symbol x}_x^* = 0.457)", \
     a using 1:4 with lines dt 4 lc rgb "#1f4fbf" title "floor", \
     b using 1:2:3 with yerrorlines pt 5 lc rgb "#c03020" title "{/Symbol n} = 0.00617 ({/Symbol x}_x^* = 0.281)", \
     b using 1:4 with lines dt 4 lc rgb "#c03020" title "floor"
} else {
plot a using 1:2:3 with yerrorlines pt 7 lc rgb "#1f4fbf" title "{/Symbol n} = 0.01 ({/Symbol x}_x^* = 0.457)", \
     a using 1:4 with lines dt 4 lc rgb "#1f4fbf" title "floor"
}
