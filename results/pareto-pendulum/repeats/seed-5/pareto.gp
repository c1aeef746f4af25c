# Regenerate with: gnuplot pareto.gp
set terminal pngcairo size 1100,650 noenhanced
set output 'pareto.png'
set grid
set key outside right top
set logscale y
set xlabel 'mean settling_time_x1 over the tuning set'
set ylabel 'mean chattering_tv over the tuning set (log)'
set title 'Speed versus chattering, feasible non-dominated points of every method, per law'
plot 'pareto_fronts.dat' index 0 using 1:2 with linespoints lw 2 pt 7 ps 0.8 lc rgb '#1f77b4' title 'FPRL tuned front (hv 0.392)', '' index 3 using 1:2 with points pt 5 ps 2.2 lc rgb '#1f77b4' title 'FPRL paper gains', 'pareto_fronts.dat' index 1 using 1:2 with linespoints lw 2 pt 7 ps 0.8 lc rgb '#d62728' title 'DPRL tuned front (hv 0.412)', '' index 4 using 1:2 with points pt 5 ps 2.2 lc rgb '#d62728' title 'DPRL paper gains', 'pareto_fronts.dat' index 2 using 1:2 with linespoints lw 2 pt 7 ps 0.8 lc rgb '#2ca02c' title 'PDPRL tuned front (hv 0.384)', '' index 5 using 1:2 with points pt 5 ps 2.2 lc rgb '#2ca02c' title 'PDPRL paper gains'
set terminal svg size 1100,650 noenhanced
set output 'pareto.svg'
set grid
set key outside right top
set logscale y
set xlabel 'mean settling_time_x1 over the tuning set'
set ylabel 'mean chattering_tv over the tuning set (log)'
set title 'Speed versus chattering, feasible non-dominated points of every method, per law'
plot 'pareto_fronts.dat' index 0 using 1:2 with linespoints lw 2 pt 7 ps 0.8 lc rgb '#1f77b4' title 'FPRL tuned front (hv 0.392)', '' index 3 using 1:2 with points pt 5 ps 2.2 lc rgb '#1f77b4' title 'FPRL paper gains', 'pareto_fronts.dat' index 1 using 1:2 with linespoints lw 2 pt 7 ps 0.8 lc rgb '#d62728' title 'DPRL tuned front (hv 0.412)', '' index 4 using 1:2 with points pt 5 ps 2.2 lc rgb '#d62728' title 'DPRL paper gains', 'pareto_fronts.dat' index 2 using 1:2 with linespoints lw 2 pt 7 ps 0.8 lc rgb '#2ca02c' title 'PDPRL tuned front (hv 0.384)', '' index 5 using 1:2 with points pt 5 ps 2.2 lc rgb '#2ca02c' title 'PDPRL paper gains'
unset output
