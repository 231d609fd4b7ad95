# SPDX-License-Identifier: GPL-3.0-or-later
# Excluded volume in the three descriptions (docs/hydro.md 7): |f1|(Delta) of the hydrostatic
# branch of the dilute and of the Enskog gas (lines) against the particle runs (points):
# Boltzmann DSMC, Enskog DSMC and MD at nu = 0.053 (box of the disk centres) and at the
# paper's nu = 0.01 (xi* = 0.4568). MD at nu = 0.053 is placed at the Delta of its disk centres' box
# ((L_y - sigma)/(L_x - sigma)), as the DSMC runs.
# Usage: gnuplot -c figures/enskog_hydro.gp ENSKOG_DIR OUT.png   (ENSKOG_DIR: docs/data/enskog)
if (ARGC < 2) { print "usage: gnuplot -c enskog_hydro.gp ENSKOG_DIR OUT.png"; exit status 2 }
e = ARG1
set terminal pngcairo size 1300,520 enhanced font "sans,12"
set output ARG2
set datafile separator ","
set datafile columnheaders
set multiplot layout 1,2 title "Navier-Stokes (lines) and particle runs (points), {/Symbol a} = 0.925"
set grid lc rgb "#dddddd"
set xlabel "{/Symbol D} = L_y / L_x"
set ylabel "|f_1|"
set yrange [0:1.5]
set key top left box opaque
b1(c) = (column(5) == 1 && strcol(7) eq "state") ? c : 1/0
bif(x) = e."/hydro/bif_".x."/bifurcation.csv"
sw(x) = e."/".x."/sweep.csv"
set title "{/Symbol n} = 0.053, L_x = 3.63 {/Symbol l} (disk centres)"
set xrange [6.0:10.0]
plot bif("nu0.053_dilute") using 1:(b1($2)) with lines lw 2 lc rgb "#2040c0" title "dilute NS", \
     bif("nu0.053_enskog") using 1:(b1($2)) with lines lw 2 lc rgb "#c02010" title "Enskog NS", \
     sw("dense1d/sweep_boltz_nu0.05_d6.5_4s") using 1:2:3 with yerrorbars pt 7 ps 1.3 lc rgb "#2040c0" title "Boltzmann DSMC", \
     sw("dense1d/sweep_boltz_nu0.05_d7.5_4s") using 1:2:3 with yerrorbars pt 7 ps 1.3 lc rgb "#2040c0" notitle, \
     sw("dense1d/sweep_enskog_nu0.05_d6.5_4s") using 1:2:3 with yerrorbars pt 5 ps 1.3 lc rgb "#c02010" title "Enskog DSMC", \
     sw("dense1d/sweep_enskog_nu0.05_d7.5_4s") using 1:2:3 with yerrorbars pt 5 ps 1.3 lc rgb "#c02010" notitle, \
     sw("dense1d/sweep_md_nu0.05_d6.5_8s") using (129.0/19):2:3 with yerrorbars pt 9 ps 1.5 lc rgb "#000000" title "MD", \
     sw("dense1d/sweep_md_nu0.05_d7.5_8s") using (149.0/19):2:3 with yerrorbars pt 9 ps 1.5 lc rgb "#000000" notitle
set title "{/Symbol n} = 0.01, {/Symbol x}^* = 0.4568 (the paper's MD conditions)"
set xrange [6.0:8.5]
plot bif("nu0.01_dilute") using 1:(b1($2)) with lines lw 2 lc rgb "#2040c0" title "dilute NS", \
     bif("nu0.01_enskog") using 1:(b1($2)) with lines lw 2 lc rgb "#c02010" title "Enskog NS", \
     sw("sweep_boltz_curve_4s") using 1:2:3 with yerrorbars pt 7 ps 1.3 lc rgb "#2040c0" title "Boltzmann DSMC", \
     sw("sweep_enskog_curve_4s") using 1:2:3 with yerrorbars pt 5 ps 1.3 lc rgb "#c02010" title "Enskog DSMC", \
     sw("sweep_md_curve_8s") using 1:2:3 with yerrorbars pt 9 ps 1.5 lc rgb "#000000" title "MD (full-box {/Symbol D})"
unset multiplot
