# SPDX-License-Identifier: GPL-3.0-or-later
# The kinetic thresholds over the exact NS one against the Knudsen number lambda_bar/L_x
# (docs/stability.md 9): linear threshold from the measured q = 1 rates, onset of the --full
# sweeps, and the effective-box prediction, with weighted straight lines to Kn = 0; WKB dashed.
# Usage: gnuplot -c figures/knudsen.gp DATA_DIR OUT.png   (DATA_DIR = docs/data/knudsen)
if (ARGC < 2) { print "usage: gnuplot -c knudsen.gp DATA_DIR OUT.png"; exit status 2 }
f = ARG1."/knudsen.csv"
set terminal pngcairo size 1300,560 enhanced font "sans,12"
set output ARG2
set datafile separator ","
set datafile columnheaders
set multiplot layout 1,2
set grid lc rgb "#dddddd"
set xlabel "Knudsen number {/Symbol l} / L_x"
set ylabel "{/Symbol D}_c / {/Symbol D}_c (exact NS)"
set key bottom left box opaque Left reverse
set xrange [0:0.22]
set yrange [0.55:1.05]
load ARG1."/knudsen_fit.gp"
do for [k = 1:2] {
  xi = (k == 1) ? 1.0221 : 0.5
  wkb = (k == 1) ? 2.5252 / 2.9161 : 3.8957 / 6.2654
  sel(x) = (abs($1 - xi) < 1e-3) ? x : 1/0
  la = value(sprintf("lin_%d_c0", k)); lb = value(sprintf("lin_%d_c1", k))
  le = value(sprintf("lin_%d_e0", k))
  oa = value(sprintf("onset_%d_c0", k)); ob = value(sprintf("onset_%d_c1", k))
  pa = value(sprintf("pred_%d_c0", k)); pb = value(sprintf("pred_%d_c1", k))
  set title sprintf("{/Symbol x}_x^* = %.4g", xi)
  lt = (la == la) ? sprintf("linear threshold; line: %.3f {/Symbol \261} %.3f at 0", la, le) : "linear threshold (rates)"
  plot 1 with lines lc rgb "#109040" lw 2 title "exact NS", \
       wkb with lines dt 2 lc rgb "#808080" lw 2 title "WKB", \
       (la == la ? la + lb * x : 1/0) with lines lc rgb "#c03020" dt 4 notitle, \
       f using (sel($4)):($6/$5):(($6-$7)/$5):(($6+$8)/$5) with yerrorbars pt 7 ps 1.2 lc rgb "#c03020" title lt, \
       (oa == oa ? oa + ob * x : 1/0) with lines lc rgb "#000000" dt 3 notitle, \
       f using (sel($4)):($9/$5):(sqrt($10**2+0.07**2)/$5) with yerrorbars pt 4 ps 1.3 lc rgb "#000000" title "onset (--full sweeps, 10x floor)", \
       (pa == pa ? pa + pb * x : 1/0) with lines lc rgb "#1f4fbf" dt 4 notitle, \
       f using (sel($4)):($11/$5):(sqrt($12**2+$13**2)/$5) with yerrorbars pt 9 ps 1.3 lc rgb "#1f4fbf" title "effective NS box (1D profile)"
}
unset multiplot
