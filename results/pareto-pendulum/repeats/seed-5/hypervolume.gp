# Regenerate with: gnuplot hypervolume.gp
set terminal pngcairo size 1500,500 noenhanced
set output 'hypervolume.png'
set grid
set multiplot layout 1,3 title 'Hypervolume (reference box normalised) against evaluations'
set xlabel 'evaluations'
set ylabel 'hypervolume'
set key bottom right
set yrange [0:*]
set title 'FPRL'
plot 'hypervolume.dat' index 0 using 1:2 with lines lw 2 lc rgb '#1f77b4' title 'nsga2', 'hypervolume.dat' index 1 using 1:2 with lines lw 2 lc rgb '#d62728' title 'moead', 'hypervolume.dat' index 2 using 1:2 with lines lw 2 lc rgb '#2ca02c' title 'epsilon', 'hypervolume.dat' index 3 using 1:2 with lines lw 2 lc rgb '#9467bd' title 'weighted'
set title 'DPRL'
plot 'hypervolume.dat' index 4 using 1:2 with lines lw 2 lc rgb '#1f77b4' title 'nsga2', 'hypervolume.dat' index 5 using 1:2 with lines lw 2 lc rgb '#d62728' title 'moead', 'hypervolume.dat' index 6 using 1:2 with lines lw 2 lc rgb '#2ca02c' title 'epsilon', 'hypervolume.dat' index 7 using 1:2 with lines lw 2 lc rgb '#9467bd' title 'weighted'
set title 'PDPRL'
plot 'hypervolume.dat' index 8 using 1:2 with lines lw 2 lc rgb '#1f77b4' title 'nsga2', 'hypervolume.dat' index 9 using 1:2 with lines lw 2 lc rgb '#d62728' title 'moead', 'hypervolume.dat' index 10 using 1:2 with lines lw 2 lc rgb '#2ca02c' title 'epsilon', 'hypervolume.dat' index 11 using 1:2 with lines lw 2 lc rgb '#9467bd' title 'weighted'
unset multiplot
set terminal svg size 1500,500 noenhanced
set output 'hypervolume.svg'
set grid
set multiplot layout 1,3 title 'Hypervolume (reference box normalised) against evaluations'
set xlabel 'evaluations'
set ylabel 'hypervolume'
set key bottom right
set yrange [0:*]
set title 'FPRL'
plot 'hypervolume.dat' index 0 using 1:2 with lines lw 2 lc rgb '#1f77b4' title 'nsga2', 'hypervolume.dat' index 1 using 1:2 with lines lw 2 lc rgb '#d62728' title 'moead', 'hypervolume.dat' index 2 using 1:2 with lines lw 2 lc rgb '#2ca02c' title 'epsilon', 'hypervolume.dat' index 3 using 1:2 with lines lw 2 lc rgb '#9467bd' title 'weighted'
set title 'DPRL'
plot 'hypervolume.dat' index 4 using 1:2 with lines lw 2 lc rgb '#1f77b4' title 'nsga2', 'hypervolume.dat' index 5 using 1:2 with lines lw 2 lc rgb '#d62728' title 'moead', 'hypervolume.dat' index 6 using 1:2 with lines lw 2 lc rgb '#2ca02c' title 'epsilon', 'hypervolume.dat' index 7 using 1:2 with lines lw 2 lc rgb '#9467bd' title 'weighted'
set title 'PDPRL'
plot 'hypervolume.dat' index 8 using 1:2 with lines lw 2 lc rgb '#1f77b4' title 'nsga2', 'hypervolume.dat' index 9 using 1:2 with lines lw 2 lc rgb '#d62728' title 'moead', 'hypervolume.dat' index 10 using 1:2 with lines lw 2 lc rgb '#2ca02c' title 'epsilon', 'hypervolume.dat' index 11 using 1:2 with lines lw 2 lc rgb '#9467bd' title 'weighted'
unset multiplot
unset output
