# Regenerate with: gnuplot reaching.gp
set terminal pngcairo size 1500,450 noenhanced
set output 'reaching.png'
set datafile separator ','
set grid
set xlabel 't (s)'
set ylabel 's'
set multiplot layout 1,3 title 'Fig. 4: s'' = -R(s) from s0 = 1, 5, 50'
set title 's0 = 1'
plot for [c=2:4] 'reaching_s0_1.csv' using 1:c with lines lw 1.5 title columnhead(c)
set title 's0 = 5'
plot for [c=2:4] 'reaching_s0_5.csv' using 1:c with lines lw 1.5 title columnhead(c)
set title 's0 = 50'
plot for [c=2:4] 'reaching_s0_50.csv' using 1:c with lines lw 1.5 title columnhead(c)
unset multiplot
set terminal svg size 1500,450 noenhanced
set output 'reaching.svg'
set datafile separator ','
set grid
set xlabel 't (s)'
set ylabel 's'
set multiplot layout 1,3 title 'Fig. 4: s'' = -R(s) from s0 = 1, 5, 50'
set title 's0 = 1'
plot for [c=2:4] 'reaching_s0_1.csv' using 1:c with lines lw 1.5 title columnhead(c)
set title 's0 = 5'
plot for [c=2:4] 'reaching_s0_5.csv' using 1:c with lines lw 1.5 title columnhead(c)
set title 's0 = 50'
plot for [c=2:4] 'reaching_s0_50.csv' using 1:c with lines lw 1.5 title columnhead(c)
unset multiplot
unset output
