# Regenerate with: gnuplot observer.gp
set terminal pngcairo size 1000,800 noenhanced
set output 'observer.png'
set datafile separator ','
set grid
set xlabel 't (s)'
set ylabel 'd, d_hat (rad/s^2)'
set multiplot layout 2,1 title 'Fig. 10: d = 0.2 sin t and its estimates (PDPRL)'
set title 'full scale'
set autoscale y
plot 'trajectory_standard.csv' using 1:10 with lines lw 2 title 'd', 'trajectory_standard.csv' using 1:11 with lines lw 1.5 title 'd_hat, standard STDO', 'trajectory_printed.csv' using 1:11 with lines lw 1 title 'd_hat, printed (26)'
set title 'zoom on d'
set yrange [-0.3:0.3]
plot 'trajectory_standard.csv' using 1:10 with lines lw 2 title 'd', 'trajectory_standard.csv' using 1:11 with lines lw 1.5 title 'd_hat, standard STDO', 'trajectory_printed.csv' using 1:11 with lines lw 1 title 'd_hat, printed (26)'
unset multiplot
set terminal svg size 1000,800 noenhanced
set output 'observer.svg'
set datafile separator ','
set grid
set xlabel 't (s)'
set ylabel 'd, d_hat (rad/s^2)'
set multiplot layout 2,1 title 'Fig. 10: d = 0.2 sin t and its estimates (PDPRL)'
set title 'full scale'
set autoscale y
plot 'trajectory_standard.csv' using 1:10 with lines lw 2 title 'd', 'trajectory_standard.csv' using 1:11 with lines lw 1.5 title 'd_hat, standard STDO', 'trajectory_printed.csv' using 1:11 with lines lw 1 title 'd_hat, printed (26)'
set title 'zoom on d'
set yrange [-0.3:0.3]
plot 'trajectory_standard.csv' using 1:10 with lines lw 2 title 'd', 'trajectory_standard.csv' using 1:11 with lines lw 1.5 title 'd_hat, standard STDO', 'trajectory_printed.csv' using 1:11 with lines lw 1 title 'd_hat, printed (26)'
unset multiplot
unset output
