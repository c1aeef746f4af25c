# Regenerate with: gnuplot reaching_time.gp (data: reaching_time_<law>[_simulated].csv)
set terminal pngcairo size 1400,900 noenhanced
set output 'reaching_time.png'
set datafile separator ','
set grid
set format x '%.0e'
set xrange [0.001:1000000]
set multiplot title 'Reaching time of s'' = -R(s): fit-reaching'
set lmargin at screen 0.08
set rmargin at screen 0.62
set tmargin at screen 0.93
set bmargin at screen 0.36
set logscale xy
set yrange [1e-3:10]
set key outside right top width -4
set xlabel ''
set ylabel 'T(s0) (s)'
plot 'reaching_time_fprl.csv' using 1:2 with lines lw 2 lc rgb '#1f77b4' title 'fprl exact', \
     'reaching_time_fprl.csv' using 1:3 with lines lw 1.5 dt 2 lc rgb '#1f77b4' title 'fprl fit (logarithmic)', \
     'reaching_time_fprl_simulated.csv' using 1:2 with points pt 7 ps 0.8 lc rgb '#1f77b4' title 'fprl rk4', \
     'reaching_time_dprl.csv' using 1:2 with lines lw 2 lc rgb '#2ca02c' title 'dprl exact', \
     'reaching_time_dprl.csv' using 1:3 with lines lw 1.5 dt 2 lc rgb '#2ca02c' title 'dprl fit (saturating)', \
     'reaching_time_dprl_simulated.csv' using 1:2 with points pt 7 ps 0.8 lc rgb '#2ca02c' title 'dprl rk4', \
     0.77777777777777779 with lines lw 1 dt 3 lc rgb '#2ca02c' title 'dprl bound 1/(k1(r-1))+1/(k2(1-r1)) = 0.7777 s', \
     'reaching_time_pdprl.csv' using 1:2 with lines lw 2 lc rgb '#d62728' title 'pdprl exact', \
     'reaching_time_pdprl.csv' using 1:3 with lines lw 1.5 dt 2 lc rgb '#d62728' title 'pdprl fit (two_stage)', \
     'reaching_time_pdprl_simulated.csv' using 1:2 with points pt 7 ps 0.8 lc rgb '#d62728' title 'pdprl rk4', \
     0.92836068036020358 with lines lw 1 dt 3 lc rgb '#d62728' title 'pdprl bound corrected (22) = 0.9283 s', \
     'reaching_time_pdprl.csv' using 1:4 with lines lw 1.5 dt 5 lc rgb '#d62728' title 'pdprl (15)+(17)+(19)', \
     4.8890556470513564 with lines lw 1 dt 4 lc rgb '#d62728' title 'pdprl (22) as printed = 4.889 s'
set tmargin at screen 0.28
set bmargin at screen 0.08
unset logscale y
set yrange [*:*]
set key outside right top
set xlabel 's0'
set ylabel 'fit - exact (%)'
plot 'reaching_time_fprl.csv' using 1:(100*($3/$2-1)) with linespoints pt 7 ps 0.4 lw 1.5 lc rgb '#1f77b4' title 'fprl', 'reaching_time_dprl.csv' using 1:(100*($3/$2-1)) with linespoints pt 7 ps 0.4 lw 1.5 lc rgb '#2ca02c' title 'dprl', 'reaching_time_pdprl.csv' using 1:(100*($3/$2-1)) with linespoints pt 7 ps 0.4 lw 1.5 lc rgb '#d62728' title 'pdprl'
unset multiplot
set terminal svg size 1400,900 noenhanced
set output 'reaching_time.svg'
set datafile separator ','
set grid
set format x '%.0e'
set xrange [0.001:1000000]
set multiplot title 'Reaching time of s'' = -R(s): fit-reaching'
set lmargin at screen 0.08
set rmargin at screen 0.62
set tmargin at screen 0.93
set bmargin at screen 0.36
set logscale xy
set yrange [1e-3:10]
set key outside right top width -4
set xlabel ''
set ylabel 'T(s0) (s)'
plot 'reaching_time_fprl.csv' using 1:2 with lines lw 2 lc rgb '#1f77b4' title 'fprl exact', \
     'reaching_time_fprl.csv' using 1:3 with lines lw 1.5 dt 2 lc rgb '#1f77b4' title 'fprl fit (logarithmic)', \
     'reaching_time_fprl_simulated.csv' using 1:2 with points pt 7 ps 0.8 lc rgb '#1f77b4' title 'fprl rk4', \
     'reaching_time_dprl.csv' using 1:2 with lines lw 2 lc rgb '#2ca02c' title 'dprl exact', \
     'reaching_time_dprl.csv' using 1:3 with lines lw 1.5 dt 2 lc rgb '#2ca02c' title 'dprl fit (saturating)', \
     'reaching_time_dprl_simulated.csv' using 1:2 with points pt 7 ps 0.8 lc rgb '#2ca02c' title 'dprl rk4', \
     0.77777777777777779 with lines lw 1 dt 3 lc rgb '#2ca02c' title 'dprl bound 1/(k1(r-1))+1/(k2(1-r1)) = 0.7777 s', \
     'reaching_time_pdprl.csv' using 1:2 with lines lw 2 lc rgb '#d62728' title 'pdprl exact', \
     'reaching_time_pdprl.csv' using 1:3 with lines lw 1.5 dt 2 lc rgb '#d62728' title 'pdprl fit (two_stage)', \
     'reaching_time_pdprl_simulated.csv' using 1:2 with points pt 7 ps 0.8 lc rgb '#d62728' title 'pdprl rk4', \
     0.92836068036020358 with lines lw 1 dt 3 lc rgb '#d62728' title 'pdprl bound corrected (22) = 0.9283 s', \
     'reaching_time_pdprl.csv' using 1:4 with lines lw 1.5 dt 5 lc rgb '#d62728' title 'pdprl (15)+(17)+(19)', \
     4.8890556470513564 with lines lw 1 dt 4 lc rgb '#d62728' title 'pdprl (22) as printed = 4.889 s'
set tmargin at screen 0.28
set bmargin at screen 0.08
unset logscale y
set yrange [*:*]
set key outside right top
set xlabel 's0'
set ylabel 'fit - exact (%)'
plot 'reaching_time_fprl.csv' using 1:(100*($3/$2-1)) with linespoints pt 7 ps 0.4 lw 1.5 lc rgb '#1f77b4' title 'fprl', 'reaching_time_dprl.csv' using 1:(100*($3/$2-1)) with linespoints pt 7 ps 0.4 lw 1.5 lc rgb '#2ca02c' title 'dprl', 'reaching_time_pdprl.csv' using 1:(100*($3/$2-1)) with linespoints pt 7 ps 0.4 lw 1.5 lc rgb '#d62728' title 'pdprl'
unset multiplot
unset output
