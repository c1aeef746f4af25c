# Regenerate with: gnuplot pareto.gp
set terminal pngcairo size 900,650 noenhanced
set output 'pareto.png'
set datafile separator ','
set grid
set key top right
set xlabel 'mean settling_time_x1 over the tuning set'
set ylabel 'mean chattering_tv over the tuning set'
set title 'Speed versus chattering: tuned gains for each weight, and the paper''s gains'
plot 'pareto.csv' using 3:4 with points pt 7 ps 1.5 title 'tuned (weighted sum)', '' using ($6 > 0 ? $3 : 1/0):4 with lines lw 1.5 title 'non-dominated front', 'pareto_baseline.csv' using 1:2 with points pt 5 ps 2 title 'paper gains'
set terminal svg size 900,650 noenhanced
set output 'pareto.svg'
set datafile separator ','
set grid
set key top right
set xlabel 'mean settling_time_x1 over the tuning set'
set ylabel 'mean chattering_tv over the tuning set'
set title 'Speed versus chattering: tuned gains for each weight, and the paper''s gains'
plot 'pareto.csv' using 3:4 with points pt 7 ps 1.5 title 'tuned (weighted sum)', '' using ($6 > 0 ? $3 : 1/0):4 with lines lw 1.5 title 'non-dominated front', 'pareto_baseline.csv' using 1:2 with points pt 5 ps 2 title 'paper gains'
unset output
