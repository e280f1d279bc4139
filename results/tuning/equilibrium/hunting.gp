set terminal pngcairo size 900,520 font ",10" noenhanced
set output "results/tuning/equilibrium/hunting.png"
set datafile separator ","
set title "From x0 = (1.9, 0, 9.5, 0): load error r - θ_l (300 s, hard plant)"
set xlabel "t [s]"; set ylabel "r - θ_l [rad]"
set xrange [20:300]; set yrange [-1e-3:1e-3]; set grid
set key top right box opaque
plot "/tmp/.../tail/trajectory.csv" every ::1 using 1:($2-$3) with lines lw 1.2 title "tail_motion formulation, 126x (contact decay -0.13 1/s): hunts",      "/tmp/.../tuned/trajectory.csv" every ::1 using 1:($2-$3) with lines lw 2 title "tune_paper, 168x (contact decay >= 1e-5 1/s): at rest",      "/tmp/.../margins/trajectory.csv" every ::1 using 1:($2-$3) with lines lw 2 dt 2 title "tune_paper_margins, 27.7x (contact decay >= 0.01 1/s): at rest"
