#!/usr/bin/env bash
# Long DSMC validations (docs/validation-dsmc.md): reference-state profiles of the narrow
# vibrated box at two resolutions, energy balance, and Haff's law in the periodic box.
# Usage: bench/validate/dsmc.sh [BUILD] [OUT]; writes runs under OUT (default out/validate-dsmc)
# and the figures to docs/figures/dsmc_*.png. Takes about 5 minutes on 2 cores.
set -euo pipefail
BUILD=${1:-build}
OUT=${2:-out/validate-dsmc}
here=$(cd "$(dirname "$0")/../.." && pwd)
V="$BUILD/vibrogas"
FIG="$here/docs/figures"
mkdir -p "$OUT" "$FIG"
run() { echo "+ vibrogas $*" >&2; nice "$V" "$@"; }

# PLOT_ONLY=1 redraws the figures from existing runs in OUT.
if [[ "${PLOT_ONLY:-0}" != 1 ]]; then
# 1. Narrow box of the paper's parameters (alpha = 0.95, xi* = 1.015, Delta = 0.5).
run dsmc --alpha 0.95 --xi 1.015 --delta 0.5 --ppc 100 --time 600 --transient 100 \
  --grid 40:1 --seed 11 -q -o "$OUT/ref_a" --force
run dsmc --alpha 0.95 --xi 1.015 --delta 0.5 --ppc 25 --cell 0.1667 --dt 0.1 --time 600 \
  --transient 100 --grid 40:1 --seed 12 -q -o "$OUT/ref_b" --force
"$V" refstate --alpha 0.95 --xi 1.015 --points 201 -o "$OUT/refstate.csv"

# 2. Homogeneous cooling, alpha = 0.9 and 0.7 (box 4 x 4 lambda_bar, 2e5 particles).
for a in 0.9 0.7; do
  run dsmc --alpha "$a" --wall periodic --lx 4 --ly 4 --cell 0.5 --particles 200000 \
    --time $([ "$a" = 0.9 ] && echo 80 || echo 150) --series-every 0.25 --grid 1:1 \
    --seed 7 -q -o "$OUT/hcs_$a" --force
done
fi

# Profiles: DSMC / NS closed form, with T normalised at x_ref = L_x/2.
for r in ref_a ref_b; do
  lx=$(awk -F': ' '/"lx"/{gsub(",","",$2); print $2; exit}' "$OUT/$r/run.json")
  awk -F, -v lx="$lx" 'NR>1{x[NR]=$1; n[NR]=$3; T[NR]=$4; Tx[NR]=$5; m=NR}
    END{for(i=2;i<=m;i++) if (x[i] < lx/2 && x[i+1] > lx/2) tref=(T[i]+T[i+1])/2;
        print "x_over_lx,n,T_over_Tref,nTx";
        for(i=2;i<=m;i++) printf "%.6f,%.6f,%.6f,%.6f\n", x[i]/lx, n[i], T[i]/tref, n[i]*Tx[i]}' \
    "$OUT/$r/fields.csv" > "$OUT/$r/profile.csv"
done
tr_half=$(awk -F, '$1 == 0.5 {print $3}' "$OUT/refstate.csv")

gnuplot <<GP
set terminal pngcairo size 900,600 font ",11" noenhanced
set datafile separator ","
set key autotitle columnheader
set output "$FIG/dsmc_refstate_profiles.png"
set multiplot layout 2,1 title "DSMC vs NS reference state: alpha = 0.95, xi* = 1.015, Delta = 0.5"
set ylabel "n / n_bar"; set key left top
plot "$OUT/refstate.csv" u 1:4 w l lw 2 t "NS closed form (refstate)", \
     "$OUT/ref_a/profile.csv" u 1:2 w p pt 7 ps 0.6 t "DSMC cells lambda/3, dt 0.2 tau", \
     "$OUT/ref_b/profile.csv" u 1:2 w p pt 6 ps 0.8 t "DSMC cells lambda/6, dt 0.1 tau"
set ylabel "T(x) / T(L_x/2)"; set xlabel "x / L_x"; set key right top
plot "$OUT/refstate.csv" u 1:(\$3/$tr_half) w l lw 2 t "NS closed form", \
     "$OUT/ref_a/profile.csv" u 1:3 w p pt 7 ps 0.6 t "DSMC lambda/3", \
     "$OUT/ref_b/profile.csv" u 1:3 w p pt 6 ps 0.8 t "DSMC lambda/6"
unset multiplot
set output "$FIG/dsmc_energy_balance.png"
unset multiplot
set xlabel "t (lambda_bar / v_b)"; set ylabel "power / N"; set key right bottom; set yrange [0.25:0.35]
plot "$OUT/ref_a/timeseries.csv" every ::1 u 1:(\$3/94600) w l t "wall power / N", \
     "$OUT/ref_a/timeseries.csv" every ::1 u 1:(\$4/94600) w l t "dissipation / N"
set output "$FIG/dsmc_haff.png"
set autoscale y
set xlabel "t (lambda_bar / sqrt(T(0)/m))"; set ylabel "sqrt(T(0)/T(t))"; set key left top
plot "$OUT/hcs_0.9/timeseries.csv" u 1:(sqrt(200000/\$2)) every 8 w p pt 7 ps 0.5 t "DSMC alpha = 0.9", \
     1 + 0.5*0.094522*sqrt(pi/2)*x w l t "Haff, zeta* = 0.094522", \
     "$OUT/hcs_0.7/timeseries.csv" u 1:(sqrt(200000/\$2)) every 8 w p pt 6 ps 0.5 t "DSMC alpha = 0.7", \
     1 + 0.5*0.255105*sqrt(pi/2)*x w l t "Haff, zeta* = 0.255105"
GP
echo "figures in $FIG"
