# Regenerate with: gnuplot robustness.gp
set terminal pngcairo size 1500,1300 noenhanced
set output 'robustness.png'
set datafile separator ','
set grid
set key top left font ',8'
set multiplot layout 4,3 title 'tuned (solid) and baseline (dashed) on the held-out set, one rig property varied'
set logscale x 2
set xlabel 'x1 encoder (counts/rev)'
set ylabel 'chattering energy (u^2/s)'
plot 'robustness.csv' using ((strcol(1) eq 'encoder' && strcol(3) eq 'baseline') ? $2 : 1/0):($4*1) with linespoints dt 2 lc rgb '#888888' title 'baseline', 'robustness.csv' using ((strcol(1) eq 'encoder' && strcol(3) eq 'tuned') ? $2 : 1/0):($4*1) with linespoints lw 1.5 lc rgb '#0060c0' title 'tuned'
unset logscale x
set xlabel 'x1 noise (deg rms)'
set ylabel 'chattering energy (u^2/s)'
plot 'robustness.csv' using ((strcol(1) eq 'noise' && strcol(3) eq 'baseline') ? $2 : 1/0):($4*1) with linespoints dt 2 lc rgb '#888888' title 'baseline', 'robustness.csv' using ((strcol(1) eq 'noise' && strcol(3) eq 'tuned') ? $2 : 1/0):($4*1) with linespoints lw 1.5 lc rgb '#0060c0' title 'tuned'
unset logscale x
set xlabel 'measurement delay (samples)'
set ylabel 'chattering energy (u^2/s)'
plot 'robustness.csv' using ((strcol(1) eq 'delay' && strcol(3) eq 'baseline') ? $2 : 1/0):($4*1) with linespoints dt 2 lc rgb '#888888' title 'baseline', 'robustness.csv' using ((strcol(1) eq 'delay' && strcol(3) eq 'tuned') ? $2 : 1/0):($4*1) with linespoints lw 1.5 lc rgb '#0060c0' title 'tuned'
set logscale x 2
set xlabel 'x1 encoder (counts/rev)'
set ylabel 'chattering TV (u)'
plot 'robustness.csv' using ((strcol(1) eq 'encoder' && strcol(3) eq 'baseline') ? $2 : 1/0):($5*1) with linespoints dt 2 lc rgb '#888888' title 'baseline', 'robustness.csv' using ((strcol(1) eq 'encoder' && strcol(3) eq 'tuned') ? $2 : 1/0):($5*1) with linespoints lw 1.5 lc rgb '#0060c0' title 'tuned'
unset logscale x
set xlabel 'x1 noise (deg rms)'
set ylabel 'chattering TV (u)'
plot 'robustness.csv' using ((strcol(1) eq 'noise' && strcol(3) eq 'baseline') ? $2 : 1/0):($5*1) with linespoints dt 2 lc rgb '#888888' title 'baseline', 'robustness.csv' using ((strcol(1) eq 'noise' && strcol(3) eq 'tuned') ? $2 : 1/0):($5*1) with linespoints lw 1.5 lc rgb '#0060c0' title 'tuned'
unset logscale x
set xlabel 'measurement delay (samples)'
set ylabel 'chattering TV (u)'
plot 'robustness.csv' using ((strcol(1) eq 'delay' && strcol(3) eq 'baseline') ? $2 : 1/0):($5*1) with linespoints dt 2 lc rgb '#888888' title 'baseline', 'robustness.csv' using ((strcol(1) eq 'delay' && strcol(3) eq 'tuned') ? $2 : 1/0):($5*1) with linespoints lw 1.5 lc rgb '#0060c0' title 'tuned'
set logscale x 2
set xlabel 'x1 encoder (counts/rev)'
set ylabel 'settling x1 (s)'
plot 'robustness.csv' using ((strcol(1) eq 'encoder' && strcol(3) eq 'baseline') ? $2 : 1/0):($6*1) with linespoints dt 2 lc rgb '#888888' title 'baseline', 'robustness.csv' using ((strcol(1) eq 'encoder' && strcol(3) eq 'tuned') ? $2 : 1/0):($6*1) with linespoints lw 1.5 lc rgb '#0060c0' title 'tuned'
unset logscale x
set xlabel 'x1 noise (deg rms)'
set ylabel 'settling x1 (s)'
plot 'robustness.csv' using ((strcol(1) eq 'noise' && strcol(3) eq 'baseline') ? $2 : 1/0):($6*1) with linespoints dt 2 lc rgb '#888888' title 'baseline', 'robustness.csv' using ((strcol(1) eq 'noise' && strcol(3) eq 'tuned') ? $2 : 1/0):($6*1) with linespoints lw 1.5 lc rgb '#0060c0' title 'tuned'
unset logscale x
set xlabel 'measurement delay (samples)'
set ylabel 'settling x1 (s)'
plot 'robustness.csv' using ((strcol(1) eq 'delay' && strcol(3) eq 'baseline') ? $2 : 1/0):($6*1) with linespoints dt 2 lc rgb '#888888' title 'baseline', 'robustness.csv' using ((strcol(1) eq 'delay' && strcol(3) eq 'tuned') ? $2 : 1/0):($6*1) with linespoints lw 1.5 lc rgb '#0060c0' title 'tuned'
set logscale x 2
set xlabel 'x1 encoder (counts/rev)'
set ylabel 'overshoot x1 (deg)'
plot 'robustness.csv' using ((strcol(1) eq 'encoder' && strcol(3) eq 'baseline') ? $2 : 1/0):($7*57.2958) with linespoints dt 2 lc rgb '#888888' title 'baseline', 'robustness.csv' using ((strcol(1) eq 'encoder' && strcol(3) eq 'tuned') ? $2 : 1/0):($7*57.2958) with linespoints lw 1.5 lc rgb '#0060c0' title 'tuned'
unset logscale x
set xlabel 'x1 noise (deg rms)'
set ylabel 'overshoot x1 (deg)'
plot 'robustness.csv' using ((strcol(1) eq 'noise' && strcol(3) eq 'baseline') ? $2 : 1/0):($7*57.2958) with linespoints dt 2 lc rgb '#888888' title 'baseline', 'robustness.csv' using ((strcol(1) eq 'noise' && strcol(3) eq 'tuned') ? $2 : 1/0):($7*57.2958) with linespoints lw 1.5 lc rgb '#0060c0' title 'tuned'
unset logscale x
set xlabel 'measurement delay (samples)'
set ylabel 'overshoot x1 (deg)'
plot 'robustness.csv' using ((strcol(1) eq 'delay' && strcol(3) eq 'baseline') ? $2 : 1/0):($7*57.2958) with linespoints dt 2 lc rgb '#888888' title 'baseline', 'robustness.csv' using ((strcol(1) eq 'delay' && strcol(3) eq 'tuned') ? $2 : 1/0):($7*57.2958) with linespoints lw 1.5 lc rgb '#0060c0' title 'tuned'
unset multiplot
set terminal svg size 1500,1300 noenhanced
set output 'robustness.svg'
set datafile separator ','
set grid
set key top left font ',8'
set multiplot layout 4,3 title 'tuned (solid) and baseline (dashed) on the held-out set, one rig property varied'
set logscale x 2
set xlabel 'x1 encoder (counts/rev)'
set ylabel 'chattering energy (u^2/s)'
plot 'robustness.csv' using ((strcol(1) eq 'encoder' && strcol(3) eq 'baseline') ? $2 : 1/0):($4*1) with linespoints dt 2 lc rgb '#888888' title 'baseline', 'robustness.csv' using ((strcol(1) eq 'encoder' && strcol(3) eq 'tuned') ? $2 : 1/0):($4*1) with linespoints lw 1.5 lc rgb '#0060c0' title 'tuned'
unset logscale x
set xlabel 'x1 noise (deg rms)'
set ylabel 'chattering energy (u^2/s)'
plot 'robustness.csv' using ((strcol(1) eq 'noise' && strcol(3) eq 'baseline') ? $2 : 1/0):($4*1) with linespoints dt 2 lc rgb '#888888' title 'baseline', 'robustness.csv' using ((strcol(1) eq 'noise' && strcol(3) eq 'tuned') ? $2 : 1/0):($4*1) with linespoints lw 1.5 lc rgb '#0060c0' title 'tuned'
unset logscale x
set xlabel 'measurement delay (samples)'
set ylabel 'chattering energy (u^2/s)'
plot 'robustness.csv' using ((strcol(1) eq 'delay' && strcol(3) eq 'baseline') ? $2 : 1/0):($4*1) with linespoints dt 2 lc rgb '#888888' title 'baseline', 'robustness.csv' using ((strcol(1) eq 'delay' && strcol(3) eq 'tuned') ? $2 : 1/0):($4*1) with linespoints lw 1.5 lc rgb '#0060c0' title 'tuned'
set logscale x 2
set xlabel 'x1 encoder (counts/rev)'
set ylabel 'chattering TV (u)'
plot 'robustness.csv' using ((strcol(1) eq 'encoder' && strcol(3) eq 'baseline') ? $2 : 1/0):($5*1) with linespoints dt 2 lc rgb '#888888' title 'baseline', 'robustness.csv' using ((strcol(1) eq 'encoder' && strcol(3) eq 'tuned') ? $2 : 1/0):($5*1) with linespoints lw 1.5 lc rgb '#0060c0' title 'tuned'
unset logscale x
set xlabel 'x1 noise (deg rms)'
set ylabel 'chattering TV (u)'
plot 'robustness.csv' using ((strcol(1) eq 'noise' && strcol(3) eq 'baseline') ? $2 : 1/0):($5*1) with linespoints dt 2 lc rgb '#888888' title 'baseline', 'robustness.csv' using ((strcol(1) eq 'noise' && strcol(3) eq 'tuned') ? $2 : 1/0):($5*1) with linespoints lw 1.5 lc rgb '#0060c0' title 'tuned'
unset logscale x
set xlabel 'measurement delay (samples)'
set ylabel 'chattering TV (u)'
plot 'robustness.csv' using ((strcol(1) eq 'delay' && strcol(3) eq 'baseline') ? $2 : 1/0):($5*1) with linespoints dt 2 lc rgb '#888888' title 'baseline', 'robustness.csv' using ((strcol(1) eq 'delay' && strcol(3) eq 'tuned') ? $2 : 1/0):($5*1) with linespoints lw 1.5 lc rgb '#0060c0' title 'tuned'
set logscale x 2
set xlabel 'x1 encoder (counts/rev)'
set ylabel 'settling x1 (s)'
plot 'robustness.csv' using ((strcol(1) eq 'encoder' && strcol(3) eq 'baseline') ? $2 : 1/0):($6*1) with linespoints dt 2 lc rgb '#888888' title 'baseline', 'robustness.csv' using ((strcol(1) eq 'encoder' && strcol(3) eq 'tuned') ? $2 : 1/0):($6*1) with linespoints lw 1.5 lc rgb '#0060c0' title 'tuned'
unset logscale x
set xlabel 'x1 noise (deg rms)'
set ylabel 'settling x1 (s)'
plot 'robustness.csv' using ((strcol(1) eq 'noise' && strcol(3) eq 'baseline') ? $2 : 1/0):($6*1) with linespoints dt 2 lc rgb '#888888' title 'baseline', 'robustness.csv' using ((strcol(1) eq 'noise' && strcol(3) eq 'tuned') ? $2 : 1/0):($6*1) with linespoints lw 1.5 lc rgb '#0060c0' title 'tuned'
unset logscale x
set xlabel 'measurement delay (samples)'
set ylabel 'settling x1 (s)'
plot 'robustness.csv' using ((strcol(1) eq 'delay' && strcol(3) eq 'baseline') ? $2 : 1/0):($6*1) with linespoints dt 2 lc rgb '#888888' title 'baseline', 'robustness.csv' using ((strcol(1) eq 'delay' && strcol(3) eq 'tuned') ? $2 : 1/0):($6*1) with linespoints lw 1.5 lc rgb '#0060c0' title 'tuned'
set logscale x 2
set xlabel 'x1 encoder (counts/rev)'
set ylabel 'overshoot x1 (deg)'
plot 'robustness.csv' using ((strcol(1) eq 'encoder' && strcol(3) eq 'baseline') ? $2 : 1/0):($7*57.2958) with linespoints dt 2 lc rgb '#888888' title 'baseline', 'robustness.csv' using ((strcol(1) eq 'encoder' && strcol(3) eq 'tuned') ? $2 : 1/0):($7*57.2958) with linespoints lw 1.5 lc rgb '#0060c0' title 'tuned'
unset logscale x
set xlabel 'x1 noise (deg rms)'
set ylabel 'overshoot x1 (deg)'
plot 'robustness.csv' using ((strcol(1) eq 'noise' && strcol(3) eq 'baseline') ? $2 : 1/0):($7*57.2958) with linespoints dt 2 lc rgb '#888888' title 'baseline', 'robustness.csv' using ((strcol(1) eq 'noise' && strcol(3) eq 'tuned') ? $2 : 1/0):($7*57.2958) with linespoints lw 1.5 lc rgb '#0060c0' title 'tuned'
unset logscale x
set xlabel 'measurement delay (samples)'
set ylabel 'overshoot x1 (deg)'
plot 'robustness.csv' using ((strcol(1) eq 'delay' && strcol(3) eq 'baseline') ? $2 : 1/0):($7*57.2958) with linespoints dt 2 lc rgb '#888888' title 'baseline', 'robustness.csv' using ((strcol(1) eq 'delay' && strcol(3) eq 'tuned') ? $2 : 1/0):($7*57.2958) with linespoints lw 1.5 lc rgb '#0060c0' title 'tuned'
unset multiplot
unset output
