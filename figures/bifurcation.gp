# SPDX-License-Identifier: GPL-3.0-or-later
# Hydrostatic bifurcation diagrams against the DSMC order parameter (docs/hydro.md):
# |f1|(Delta) of the nonuniform branch (solid: stable, dashed: unstable) with the DSMC sweeps
# of docs/data/full at the same xi*, and the coefficient c2 and the fold over xi*.
# Usage: gnuplot -c figures/bifurcation.gp HYDRO_DIR DSMC_DIR OUT.png
# (HYDRO_DIR: docs/data/hydro; DSMC_DIR: docs/data/full)
if (ARGC < 3) { print "usage: gnuplot -c bifurcation.gp HYDRO_DIR DSMC_DIR OUT.png"; exit status 2 }
h = ARG1
d = ARG2
set terminal pngcairo size 1300,1000 enhanced font "sans,12"
set output ARG3
set datafile separator ","
set datafile columnheaders
set multiplot layout 2,2 title "Hydrostatic states (dilute NS, grid 128 x 96) and DSMC |f_1|"
set grid lc rgb "#dddddd"
set xlabel "{/Symbol D} = L_y / L_x"
set ylabel "|f_1|"
set yrange [0:1.05]
set key top left box opaque
br(x) = h."/vibrating_xi".x."_g128x96/bifurcation.csv"
st(c) = (column(5) == 1 && column(6) == 1 && strcol(7) eq "state") ? c : 1/0
un(c) = (column(5) == 1 && column(6) == 0 && strcol(7) eq "state") ? c : 1/0
set title "{/Symbol x}^* = 0.5 and 0.75 (supercritical)"
set xrange [3.8:7.4]
plot br("0.5") using 1:(st($2)) with lines lw 2 lc rgb "#c02010" title "hydro {/Symbol x}^* = 0.5", \
     d."/dsmc_a0.95_xi0.5_sweep.csv" using 1:2:3 with yerrorbars pt 7 lc rgb "#c02010" title "DSMC {/Symbol a} = 0.95", \
     br("0.75") using 1:(st($2)) with lines lw 2 lc rgb "#2040c0" title "hydro {/Symbol x}^* = 0.75", \
     d."/dsmc_a0.95_xi0.75_sweep.csv" using 1:2:3 with yerrorbars pt 5 lc rgb "#2040c0" title "DSMC {/Symbol a} = 0.95"
set title "{/Symbol x}^* = 1.022 (supercritical, c_2 = 0.088)"
set xrange [2.0:3.2]
plot br("1.0221") using 1:(st($2)) with lines lw 2 lc rgb "#000000" title "hydro", \
     d."/dsmc_a0.95_lx10_sweep.csv" using 1:2:3 with yerrorbars pt 7 lc rgb "#c02010" title "DSMC {/Symbol a} = 0.95", \
     d."/dsmc_a0.90_xi1.022_sweep.csv" using 1:2:3 with yerrorbars pt 5 lc rgb "#2040c0" title "DSMC {/Symbol a} = 0.90", \
     d."/dsmc_a0.97_xi1.022_sweep.csv" using 1:2:3 with yerrorbars pt 9 lc rgb "#208020" title "DSMC {/Symbol a} = 0.97"
set title "{/Symbol x}^* = 1.3 and 1.6 (subcritical)"
set xrange [1.2:2.4]
plot br("1.3") using 1:(st($2)) with lines lw 2 lc rgb "#c02010" title "hydro {/Symbol x}^* = 1.3", \
     br("1.3") using 1:(un($2)) with lines lw 2 dt 2 lc rgb "#c02010" notitle, \
     d."/dsmc_a0.95_xi1.3_sweep.csv" using 1:2:3 with yerrorbars pt 7 lc rgb "#c02010" title "DSMC {/Symbol a} = 0.95", \
     br("1.6") using 1:(st($2)) with lines lw 2 lc rgb "#2040c0" title "hydro {/Symbol x}^* = 1.6", \
     br("1.6") using 1:(un($2)) with lines lw 2 dt 2 lc rgb "#2040c0" notitle, \
     d."/dsmc_a0.95_xi1.6_sweep.csv" using 1:2:3 with yerrorbars pt 5 lc rgb "#2040c0" title "DSMC {/Symbol a} = 0.95"
set title "Near the branch point: {/Symbol D} - {/Symbol D}_b = c_2 |f_1|^2; fold"
set xrange [0.2:2.1]
set xlabel "{/Symbol x}_x^*"
set ylabel "c_2"
set yrange [-0.3:1.1]
set y2label "{/Symbol D}_{fold} / {/Symbol D}_b"
set y2range [0.3:1.02]
set y2tics
set ytics nomirror
set key bottom left
s = h."/summary.csv"
g128(c) = strcol(3) eq "128x96" ? c : 1/0
plot s using (strcol(1) eq "vibrating" ? g128($2) : 1/0):7 with points pt 7 ps 1.2 lc rgb "#000000" title "c_2, vibrating", \
     s using (strcol(1) eq "thermal" ? g128($2) : 1/0):7 with points pt 5 ps 1.2 lc rgb "#808080" title "c_2, thermal", \
     s using (strcol(1) eq "vibrating" ? g128($2) : 1/0):($8/$5) axes x1y2 with points pt 6 ps 1.2 lc rgb "#c02010" title "fold, vibrating", \
     s using (strcol(1) eq "thermal" ? g128($2) : 1/0):($8/$5) axes x1y2 with points pt 4 ps 1.2 lc rgb "#2040c0" title "fold, thermal", \
     0 with lines lc rgb "#000000" notitle
unset multiplot
