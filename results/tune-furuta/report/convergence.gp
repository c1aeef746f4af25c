# Regenerate with: gnuplot convergence.gp
set terminal pngcairo size 1000,500 noenhanced
set output 'convergence.png'
set datafile separator ','
set grid
set key top right
set xlabel 'evaluation'
set ylabel 'cost J'
set logscale y
set title 'best cost so far (line) and each evaluation (dots), per stage'
set yrange [*:*]
plot 'convergence.csv' using 1:($2==0?$3:1/0) with points pt 7 ps 0.3 lc 1 notitle, 'convergence.csv' using 1:($2==0?$4:1/0) with lines lw 2 lc 1 title 'stage 0', 'convergence.csv' using 1:($2==1?$3:1/0) with points pt 7 ps 0.3 lc 2 notitle, 'convergence.csv' using 1:($2==1?$4:1/0) with lines lw 2 lc 2 title 'stage 1'
set terminal svg size 1000,500 noenhanced
set output 'convergence.svg'
set datafile separator ','
set grid
set key top right
set xlabel 'evaluation'
set ylabel 'cost J'
set logscale y
set title 'best cost so far (line) and each evaluation (dots), per stage'
set yrange [*:*]
plot 'convergence.csv' using 1:($2==0?$3:1/0) with points pt 7 ps 0.3 lc 1 notitle, 'convergence.csv' using 1:($2==0?$4:1/0) with lines lw 2 lc 1 title 'stage 0', 'convergence.csv' using 1:($2==1?$3:1/0) with points pt 7 ps 0.3 lc 2 notitle, 'convergence.csv' using 1:($2==1?$4:1/0) with lines lw 2 lc 2 title 'stage 1'
unset output
