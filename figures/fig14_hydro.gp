# SPDX-License-Identifier: GPL-3.0-or-later
# Extra figure 14 (docs/hydro.md): the hydrostatic bifurcation branch of the 2D granular NS
# equations (solid: stable, dashed: unstable; Delta over its branch point, which is the exact
# marginal Delta_c) and the measured DSMC |f1| of each DSMC series (Delta over the exact Delta_c).
# Usage: gnuplot -c figures/fig14_hydro.gp PAPER_DIR
if (ARGC < 1) { print "usage: gnuplot -c fig14_hydro.gp PAPER_DIR"; exit status 2 }
dir = ARG1
set terminal pngcairo size 900,640 enhanced font "sans,12"
set output dir."/fig14.png"
set datafile separator ","
set datafile columnheaders
hy = system("ls ".dir."/data/fig14_hydro_*.csv 2>/dev/null")
set xlabel "{/Symbol D} / {/Symbol D}_c (exact NS marginal)"
set ylabel "|f_1|"
set grid lc rgb "#dddddd"
set key top left box opaque
set xrange [0.75:1.15]
set yrange [0:1.05]
set title "Hydrostatic branch of the NS equations (lines) and DSMC |f_1| (points)"
st(c) = column(3) == 1 ? c : 1/0
un(c) = column(3) == 0 ? c : 1/0
plot for [i=1:words(hy)] word(hy, i) using 1:(st($2)) with lines lw 2 lc i \
       title sprintf("hydro {/Symbol x}^* = %s", system("awk -F, 'NR==2{print $4}' ".word(hy, i))), \
     for [i=1:words(hy)] word(hy, i) using 1:(un($2)) with lines lw 2 dt 2 lc i notitle, \
     for [i=1:words(hy)] system("echo ".word(hy, i)." | sed 's/fig14_hydro_/fig14_dsmc_/'") \
       using 1:2:3 with yerrorbars pt 7 lc i notitle
