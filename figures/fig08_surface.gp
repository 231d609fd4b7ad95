# SPDX-License-Identifier: GPL-3.0-or-later
# Fig. 8: stationary density n(x,y)/n_bar as a heat map (the paper shows a 3D surface); lengths in lambda_bar.
# Usage: gnuplot -c figures/fig08_surface.gp PAPER_DIR   (reads DIR/data/fig08_fields.csv, writes DIR/fig08.png)
if (ARGC < 1) { print "usage: gnuplot -c fig08_surface.gp PAPER_DIR"; exit status 2 }
dir = ARG1
set terminal pngcairo size 1100,560 enhanced font "sans,12"
set output dir."/fig08.png"
set datafile separator ","
set datafile columnheaders
set multiplot title "Fig. 8: MD n/n_{bar}, {/Symbol n}=0.01, {/Symbol a}=0.925, L_x=100{/Symbol s}, {/Symbol D}=6.4"
set origin 0.0,0.0
set size 0.42,0.95
set xlabel "x / {/Symbol l}_{bar}"
set ylabel "y / {/Symbol l}_{bar}"
set cblabel "n / n_{bar}"
set palette rgbformulae 33,13,10
set autoscale fix
plot dir."/data/fig08_fields.csv" using 1:2:3 with image notitle
set origin 0.40,0.0
set size 0.60,0.95
set view 55, 35, 1.0, 1.1
set xlabel "x / {/Symbol l}_{bar}" offset 0,-1
set ylabel "y / {/Symbol l}_{bar}" offset 2,0
set zlabel "n/n_{bar}" rotate
set ticslevel 0
set dgrid3d 30,40 qnorm 2
set pm3d implicit at s
unset colorbox
unset cblabel
splot dir."/data/fig08_fields.csv" using 1:2:3 with lines lc rgb "#303030" lw 0.5 notitle
unset multiplot
