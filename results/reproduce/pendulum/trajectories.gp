# Regenerate with: gnuplot trajectories.gp
set terminal pngcairo size 1200,800 noenhanced
set output 'trajectories.png'
set datafile separator ','
set key autotitle columnhead
set grid
set xlabel 't (s)'
set multiplot layout 2,2 title 'Section 3.2.1 (d = 0)'
set ylabel 'x1 (deg)'
plot 'trajectory_fprl.csv' using 1:($2*57.2958) with lines lw 1.5 title 'fprl', 'trajectory_dprl.csv' using 1:($2*57.2958) with lines lw 1.5 title 'dprl', 'trajectory_pdprl.csv' using 1:($2*57.2958) with lines lw 1.5 title 'pdprl'
set ylabel 'x3 (m)'
plot 'trajectory_fprl.csv' using 1:($4*1) with lines lw 1.5 title 'fprl', 'trajectory_dprl.csv' using 1:($4*1) with lines lw 1.5 title 'dprl', 'trajectory_pdprl.csv' using 1:($4*1) with lines lw 1.5 title 'pdprl'
set ylabel 'u'
plot 'trajectory_fprl.csv' using 1:($6*1) with lines lw 1.5 title 'fprl', 'trajectory_dprl.csv' using 1:($6*1) with lines lw 1.5 title 'dprl', 'trajectory_pdprl.csv' using 1:($6*1) with lines lw 1.5 title 'pdprl'
set ylabel 's1'
plot 'trajectory_fprl.csv' using 1:($7*1) with lines lw 1.5 title 'fprl', 'trajectory_dprl.csv' using 1:($7*1) with lines lw 1.5 title 'dprl', 'trajectory_pdprl.csv' using 1:($7*1) with lines lw 1.5 title 'pdprl'
unset multiplot
set terminal svg size 1200,800 noenhanced
set output 'trajectories.svg'
set datafile separator ','
set key autotitle columnhead
set grid
set xlabel 't (s)'
set multiplot layout 2,2 title 'Section 3.2.1 (d = 0)'
set ylabel 'x1 (deg)'
plot 'trajectory_fprl.csv' using 1:($2*57.2958) with lines lw 1.5 title 'fprl', 'trajectory_dprl.csv' using 1:($2*57.2958) with lines lw 1.5 title 'dprl', 'trajectory_pdprl.csv' using 1:($2*57.2958) with lines lw 1.5 title 'pdprl'
set ylabel 'x3 (m)'
plot 'trajectory_fprl.csv' using 1:($4*1) with lines lw 1.5 title 'fprl', 'trajectory_dprl.csv' using 1:($4*1) with lines lw 1.5 title 'dprl', 'trajectory_pdprl.csv' using 1:($4*1) with lines lw 1.5 title 'pdprl'
set ylabel 'u'
plot 'trajectory_fprl.csv' using 1:($6*1) with lines lw 1.5 title 'fprl', 'trajectory_dprl.csv' using 1:($6*1) with lines lw 1.5 title 'dprl', 'trajectory_pdprl.csv' using 1:($6*1) with lines lw 1.5 title 'pdprl'
set ylabel 's1'
plot 'trajectory_fprl.csv' using 1:($7*1) with lines lw 1.5 title 'fprl', 'trajectory_dprl.csv' using 1:($7*1) with lines lw 1.5 title 'dprl', 'trajectory_pdprl.csv' using 1:($7*1) with lines lw 1.5 title 'pdprl'
unset multiplot
unset output
