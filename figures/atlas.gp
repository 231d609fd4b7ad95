# SPDX-License-Identifier: GPL-3.0-or-later
# vibrogas atlas: Delta_c from simulation at every (alpha, xi*) with the WKB and exact NS
# marginal values of the same points, as the paper's Fig. 1.
# Usage: gnuplot -c figures/atlas.gp ATLAS_DIR   (reads DIR/atlas.csv, writes DIR/atlas.png)
if (ARGC < 1) { print "usage: gnuplot -c atlas.gp ATLAS_DIR"; exit status 2 }
dir = ARG1
set terminal pngcairo size 1000,720 enhanced font "sans,12"
set output dir."/atlas.png"
set datafile separator ","
set datafile columnheaders
f = dir."/atlas.csv"
set xlabel "{/Symbol x}_x^*"
set ylabel "{/Symbol D}_c = L_y / L_x"
set grid lc rgb "#dddddd"
set key top right box opaque
set title "Marginal stability from simulation (vibrogas atlas)"
plot f using (column("xi_star")):(column("delta_c_wkb")) with points pt 4 ps 1.5 lc rgb "#1f4fbf" title "WKB", \
     f using (column("xi_star")):(column("delta_c_exact")) with points pt 8 ps 1.5 lc rgb "#109040" title "exact NS", \
     f using (column("xi_star")):(column("delta_c")):(column("err")) with yerrorbars pt 7 ps 1.5 lc rgb "#000000" title "simulation (10x floor)"
