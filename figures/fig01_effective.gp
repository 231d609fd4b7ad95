# SPDX-License-Identifier: GPL-3.0-or-later
# Fig. 1 with the finite-Knudsen prediction (docs/stability.md 9): the exact NS and WKB
# marginal curves (vibrating wall), the --full DSMC (filled) and MD (open) thresholds
# (10x floor), and the effective-NS-box prediction from each point's own 1D profile.
# Usage: gnuplot -c figures/fig01_effective.gp THEORY_DIR DATA_DIR OUT.png
#   THEORY_DIR: exact.csv, wkb.csv from `vibrogas marginal --xi-range ... --method exact|wkb`
#   DATA_DIR: docs/data (full/fig01_points.csv, knudsen/effective.csv)
if (ARGC < 3) { print "usage: gnuplot -c fig01_effective.gp THEORY_DIR DATA_DIR OUT.png"; exit status 2 }
set terminal pngcairo size 1000,720 enhanced font "sans,12"
set output ARG3
set datafile separator ","
set datafile columnheaders
pt = ARG2."/full/fig01_points.csv"
ef = ARG2."/knudsen/effective.csv"
full = " dsmc_a0.95_xi0.50 dsmc_a0.95_xi0.75 dsmc_a0.90_xi1.022 dsmc_a0.95_xi1.022 dsmc_a0.97_xi1.022 dsmc_a0.95_xi1.30 dsmc_a0.95_xi1.60 md_nu0.01 md_nu0.00617 "
sel(v) = (strstrt(full, " ".strcol(1)." ") > 0 && abs(column("window_lo") - 0.4) < 1e-9) ? v : NaN
isdsmc(v) = (strcol(1) eq "dsmc") ? v : NaN
ismd(v) = (strcol(1) eq "md") ? v : NaN
set xrange [0.2:1.8]
set yrange [0:13]
set xlabel "{/Symbol x}_x^*"
set ylabel "{/Symbol D}_c = L_y / L_x"
set grid lc rgb "#dddddd"
set key top right box opaque
set title "Fig. 1 with the effective NS box of each point's own 1D profile"
plot ARG1."/exact.csv" using 1:4 with lines lw 2 lc rgb "#109040" title "exact NS", \
     ARG1."/wkb.csv" using 1:4 with lines lw 2 dt 2 lc rgb "#1f4fbf" title "WKB", \
     pt using (column("xi")):(isdsmc(column("delta_c"))):(column("err")) with yerrorbars pt 7 ps 1.4 lc rgb "#000000" title "DSMC (--full, 10x floor)", \
     pt using (column("xi")):(ismd(column("delta_c"))):(column("err")) with yerrorbars pt 6 ps 1.7 lw 1.5 lc rgb "#000000" title "MD (--full, 10x floor)", \
     ef using (sel(column("xi_star"))):(sel(column("delta_pred"))):(column("delta_pred_err")) with yerrorbars pt 8 ps 1.6 lw 1.5 lc rgb "#c03020" title "effective NS box (prediction)"
