# SPDX-License-Identifier: GPL-3.0-or-later
# A DSMC cluster beside the dilute hydrostatic state (docs/hydro.md 4.4): density maps n/n_bar
# (log scale) of two fields.csv files, and the strip profile (mean of n over x >= 3 L_x / 4)
# against y/L_y.
# Usage: gnuplot -c figures/cluster_fields.gp DSMC_FIELDS HYDRO_FIELDS OUT.png "DSMC TITLE" "HYDRO TITLE"
if (ARGC < 5) { print "usage: gnuplot -c cluster_fields.gp DSMC.csv HYDRO.csv OUT.png T1 T2"; exit status 2 }
set terminal pngcairo size 1400,520 enhanced font "sans,11"
set output ARG3
set datafile separator ","
set datafile columnheaders
set multiplot layout 1,3 title "Corner cluster: DSMC against the dilute hydrostatic state"
set logscale cb
set cbrange [0.3:100]
set palette defined (0 "#ffffff", 1 "#80b0ff", 2 "#2040c0", 3 "#000000")
set xlabel "x / {/Symbol l}"
set ylabel "y / {/Symbol l}"
set size ratio -1
set title ARG4
plot ARG1 using 1:2:3 with image notitle
set title ARG5
plot ARG2 using 1:2:3 with image notitle
unset logscale cb
set size noratio
set title "strip x {/Symbol \263} 3L_x/4"
set xlabel "y / L_y"
set ylabel "n / n_{bar}"
set logscale y
set key top right
stats ARG1 using 1 nooutput name "D"
stats ARG2 using 1 nooutput name "H"
stats ARG1 using 2 nooutput name "DY"
stats ARG2 using 2 nooutput name "HY"
plot ARG1 using ($1 >= 0.75 * (D_max + D_min) ? $2 / (DY_max + DY_min) : 1/0):3 with points pt 7 ps 0.5 lc rgb "#c02010" title ARG4, \
     ARG2 using ($1 >= 0.75 * (H_max + H_min) ? $2 / (HY_max + HY_min) : 1/0):3 with points pt 6 ps 0.5 lc rgb "#2040c0" title ARG5
unset multiplot
