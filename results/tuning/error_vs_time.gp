set terminal pngcairo size 1000,700 enhanced font ',11'
set output 'error_vs_time.png'
set datafile separator ','
set logscale xy
set xrange [10:1000]
set format y '10^{%L}'
set grid
set key bottom left opaque box font ',10'
set xlabel 't [s]'
set ylabel '|r - y(t)| [rad]'
set title 'Load error over 10-1000 s on the hard plant, from the 8 starts of tune\_paper'
plot 'error_vs_time.csv' using 1:'paper_worst' with lines lw 2.2 lc rgb '#ff7f0e' title 'paper: worst over the 8 starts', \
     'error_vs_time.csv' using 1:'paper_paper_x0' with lines lw 1.2 dt 2 lc rgb '#ff7f0e' title 'paper: from the paper x0', \
     'error_vs_time.csv' using 1:'finite_time_optimum_worst' with lines lw 2.2 lc rgb '#1f77b4' title 'finite-time optimum: worst over the 8 starts', \
     'error_vs_time.csv' using 1:'finite_time_optimum_paper_x0' with lines lw 1.2 dt 2 lc rgb '#1f77b4' title 'finite-time optimum: from the paper x0', \
     'error_vs_time.csv' using 1:'equilibrium_optimum_worst' with lines lw 2.2 lc rgb '#2ca02c' title 'equilibrium optimum: worst over the 8 starts', \
     'error_vs_time.csv' using 1:'equilibrium_optimum_paper_x0' with lines lw 1.2 dt 2 lc rgb '#2ca02c' title 'equilibrium optimum: from the paper x0', \
     'error_vs_time.csv' using 1:'window___error_at_100_s_worst' with lines lw 2.2 lc rgb '#d62728' title 'window + error at 100 s: worst over the 8 starts', \
     'error_vs_time.csv' using 1:'window___error_at_100_s_paper_x0' with lines lw 1.2 dt 2 lc rgb '#d62728' title 'window + error at 100 s: from the paper x0', \
     'error_vs_time.csv' using 1:'margins_worst' with lines lw 2.2 lc rgb '#9467bd' title 'margins: worst over the 8 starts', \
     'error_vs_time.csv' using 1:'margins_paper_x0' with lines lw 1.2 dt 2 lc rgb '#9467bd' title 'margins: from the paper x0'
