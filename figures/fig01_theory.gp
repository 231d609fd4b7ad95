# SPDX-License-Identifier: GPL-3.0-or-later
# Theory part of the paper's Fig. 1: critical aspect ratio Delta_c(xi_x*), WKB and exact, both walls.
# Usage: gnuplot -c figures/fig01_theory.gp DATA_DIR OUT.png
# DATA_DIR holds the CSV files of `vibrogas marginal` (figures/fig01_theory.sh makes them):
#   wkb_vibrating.csv wkb_thermal.csv exact_vibrating.csv exact_thermal.csv
# columns xi_x_star,k_c,xi_y_star,delta_c,case (empty numbers where case = none).
if (ARGC < 2) { print "usage: gnuplot -c fig01_theory.gp DATA_DIR OUT.png"; exit status 2 }
dir = ARG1
set terminal pngcairo size 1000,720 enhanced font "sans,12"
set output ARG2
set datafile separator ","
set datafile columnheaders
set logscale y
set xrange [0.2:3]
set yrange [0.08:40]
set xlabel "{/Symbol x}_x^*"
set ylabel "{/Symbol D}_c = L_y / L_x"
set grid xtics ytics mytics lc rgb "#dddddd"
set key top right box opaque
set title "Marginal stability curve (dilute NS, sawtooth-limit vibrating wall vs thermal wall)"
f(name) = sprintf("%s/%s.csv", dir, name)
# case filter: the value of column 4 when column 5 is `c`, else NaN (not drawn)
only(c) = (strcol(5) eq c) ? column(4) : NaN
plot \
  f("wkb_vibrating") using 1:(only("b")) with lines lw 2.5 lc rgb "#1f4fbf" dt 1 title "WKB vibrating, case b", \
  f("wkb_vibrating") using 1:(only("c")) with lines lw 2.5 lc rgb "#1f4fbf" dt 2 title "WKB vibrating, case c", \
  f("wkb_thermal")   using 1:4 with lines lw 2.5 lc rgb "#c03020" dt 3 title "WKB thermal", \
  f("exact_vibrating") using 1:4 with lines lw 2 lc rgb "#109040" dt 1 title "exact vibrating", \
  f("exact_thermal")   using 1:4 with lines lw 2 lc rgb "#e08000" dt 1 title "exact thermal", \
  1.626/x with lines lw 1 lc rgb "#606060" dt 4 title "1.626/{/Symbol x}_x^* (WKB, small {/Symbol x})", \
  pi/x with lines lw 1 lc rgb "#109040" dt 4 title "{/Symbol p}/{/Symbol x}_x^* (exact, small {/Symbol x})", \
  1.6/x**2 with lines lw 1 lc rgb "#000000" dt 5 title "1.6/{/Symbol x}_x^{*2} (LMS, quoted)"
