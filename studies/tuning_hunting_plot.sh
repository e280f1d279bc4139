#!/usr/bin/env bash
# results/tuning/equilibrium/hunting.png: load error of three designs from x0 = (1.9, 0, 9.5, 0), 300 s —
# the tail_motion formulation's 126x design (contact_decay_rate < 0: it hunts), the shipped
# tune_paper design (contact_decay_rate >= 1e-5) and tune_paper_margins' (>= 0.01): both come to rest.
#   bash studies/tuning_hunting_plot.sh [build/gts]
set -euo pipefail
GTS=${1:-build/gts}
OUT=results/tuning/equilibrium
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
X0="{theta_l: 1.9, omega_l: 0.0, theta_m: 9.5, omega_m: 0.0}"
for d in tail:$OUT/tail_motion/nlopt/design.yaml tuned:$OUT/design.yaml margins:$OUT/margins/design.yaml; do
  "$GTS" simulate "${d#*:}" --no-plots --out "$TMP/${d%%:*}" --set simulation.t_final=300 \
    --set simulation.output_dt=0.05 --set "initial_state=$X0" > /dev/null 2>&1
done
cat > "$OUT/hunting.gp" <<GP
set terminal pngcairo size 900,520 font ",10" noenhanced
set output "$OUT/hunting.png"
set datafile separator ","
set title "From x0 = (1.9, 0, 9.5, 0): load error r - θ_l (300 s, hard plant)"
set xlabel "t [s]"; set ylabel "r - θ_l [rad]"
set xrange [20:300]; set yrange [-1e-3:1e-3]; set grid
set key top right box opaque
plot "$TMP/tail/trajectory.csv" every ::1 using 1:(\$2-\$3) with lines lw 1.2 title "tail_motion formulation, 126x (contact decay -0.13 1/s): hunts", \
     "$TMP/tuned/trajectory.csv" every ::1 using 1:(\$2-\$3) with lines lw 2 title "tune_paper, 168x (contact decay >= 1e-5 1/s): at rest", \
     "$TMP/margins/trajectory.csv" every ::1 using 1:(\$2-\$3) with lines lw 2 dt 2 title "tune_paper_margins, 27.7x (contact decay >= 0.01 1/s): at rest"
GP
gnuplot "$OUT/hunting.gp"
sed -i "s|$TMP|/tmp/...|g" "$OUT/hunting.gp"   # the data were scratch files
echo "wrote $OUT/hunting.png" >&2
