# SPDX-License-Identifier: GPL-3.0-or-later
# Leading growth rate of the linearized hydrodynamics over (xi*, Delta), q = 1..3, with the exact
# marginal curve; one panel per wall (docs/stability.md, "Growth rates").
# Usage: gnuplot -c figures/linear_map.gp DATA_DIR ALPHA OUT.png
# (DATA_DIR holds lead_{vibrating,thermal}_aALPHA.csv of docs/data/linear/map.sh)
if (ARGC < 3) { print "usage: gnuplot -c linear_map.gp DATA_DIR ALPHA OUT.png"; exit status 2 }
dir = ARG1
a = ARG2
set terminal pngcairo size 1300,560 enhanced font "sans,12"
set output ARG3
set datafile separator ","
set datafile columnheaders
set multiplot layout 1,2 title "Leading Re s over q = 1, 2, 3 (v_b/{/Symbol l}, or (T_w/m)^{1/2}/{/Symbol l} for the thermal wall), {/Symbol a} = ".a
set logscale y
set xlabel "{/Symbol x}_x^*"
set ylabel "{/Symbol D} = L_y / L_x"
set grid lc rgb "#dddddd"
set palette defined (-0.06 "#2040c0", -0.01 "#a0c0ff", 0 "#ffffff", 0.01 "#ffb080", 0.03 "#c02010")
set cbrange [-0.06:0.03]
set cblabel "Re s"
set key bottom left box opaque
do for [w in "vibrating thermal"] {
  f = dir."/lead_".w."_a".a.".csv"
  set title w." wall"
  plot f using 1:2:5 with points pt 5 ps 0.9 lc palette notitle, \
       f using 1:9 with lines lw 2 lc rgb "#000000" title "exact marginal curve {/Symbol D}_c"
}
unset multiplot
