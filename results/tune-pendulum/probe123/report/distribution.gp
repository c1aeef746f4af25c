# Regenerate with: gnuplot distribution.gp
set terminal pngcairo size 1400,1140 noenhanced
set output 'distribution.png'
set datafile separator ','
set grid ytics
set style fill empty
set boxwidth 0.5
set style boxplot nooutliers
unset key
set xrange [0.4:3.6]
set xtics ('fprl' 1, 'dprl' 2, 'pdprl' 3)
set multiplot layout 3,3 title 'distribution over the scenarios (box: quartiles, whiskers 1.5 IQR; dots: every scenario)'
set title 'chattering_energy'
plot 'distribution_fprl.csv' using (1):24 with boxplot lc 1, 'distribution_fprl.csv' using (1 + 0.3*($2/96.0 - 0.5)):24 with points pt 7 ps 0.4 lc 1, 'distribution_dprl.csv' using (2):24 with boxplot lc 2, 'distribution_dprl.csv' using (2 + 0.3*($2/96.0 - 0.5)):24 with points pt 7 ps 0.4 lc 2, 'distribution_pdprl.csv' using (3):24 with boxplot lc 3, 'distribution_pdprl.csv' using (3 + 0.3*($2/96.0 - 0.5)):24 with points pt 7 ps 0.4 lc 3
set title 'settling_time_x1'
plot 'distribution_fprl.csv' using (1):5 with boxplot lc 1, 'distribution_fprl.csv' using (1 + 0.3*($2/96.0 - 0.5)):5 with points pt 7 ps 0.4 lc 1, 'distribution_dprl.csv' using (2):5 with boxplot lc 2, 'distribution_dprl.csv' using (2 + 0.3*($2/96.0 - 0.5)):5 with points pt 7 ps 0.4 lc 2, 'distribution_pdprl.csv' using (3):5 with boxplot lc 3, 'distribution_pdprl.csv' using (3 + 0.3*($2/96.0 - 0.5)):5 with points pt 7 ps 0.4 lc 3
set title 'settling_time_x3'
plot 'distribution_fprl.csv' using (1):7 with boxplot lc 1, 'distribution_fprl.csv' using (1 + 0.3*($2/96.0 - 0.5)):7 with points pt 7 ps 0.4 lc 1, 'distribution_dprl.csv' using (2):7 with boxplot lc 2, 'distribution_dprl.csv' using (2 + 0.3*($2/96.0 - 0.5)):7 with points pt 7 ps 0.4 lc 2, 'distribution_pdprl.csv' using (3):7 with boxplot lc 3, 'distribution_pdprl.csv' using (3 + 0.3*($2/96.0 - 0.5)):7 with points pt 7 ps 0.4 lc 3
set title 'overshoot_x1'
plot 'distribution_fprl.csv' using (1):9 with boxplot lc 1, 'distribution_fprl.csv' using (1 + 0.3*($2/96.0 - 0.5)):9 with points pt 7 ps 0.4 lc 1, 'distribution_dprl.csv' using (2):9 with boxplot lc 2, 'distribution_dprl.csv' using (2 + 0.3*($2/96.0 - 0.5)):9 with points pt 7 ps 0.4 lc 2, 'distribution_pdprl.csv' using (3):9 with boxplot lc 3, 'distribution_pdprl.csv' using (3 + 0.3*($2/96.0 - 0.5)):9 with points pt 7 ps 0.4 lc 3
set title 'chattering_tv'
plot 'distribution_fprl.csv' using (1):25 with boxplot lc 1, 'distribution_fprl.csv' using (1 + 0.3*($2/96.0 - 0.5)):25 with points pt 7 ps 0.4 lc 1, 'distribution_dprl.csv' using (2):25 with boxplot lc 2, 'distribution_dprl.csv' using (2 + 0.3*($2/96.0 - 0.5)):25 with points pt 7 ps 0.4 lc 2, 'distribution_pdprl.csv' using (3):25 with boxplot lc 3, 'distribution_pdprl.csv' using (3 + 0.3*($2/96.0 - 0.5)):25 with points pt 7 ps 0.4 lc 3
set title 'max_abs_u'
plot 'distribution_fprl.csv' using (1):23 with boxplot lc 1, 'distribution_fprl.csv' using (1 + 0.3*($2/96.0 - 0.5)):23 with points pt 7 ps 0.4 lc 1, 'distribution_dprl.csv' using (2):23 with boxplot lc 2, 'distribution_dprl.csv' using (2 + 0.3*($2/96.0 - 0.5)):23 with points pt 7 ps 0.4 lc 2, 'distribution_pdprl.csv' using (3):23 with boxplot lc 3, 'distribution_pdprl.csv' using (3 + 0.3*($2/96.0 - 0.5)):23 with points pt 7 ps 0.4 lc 3
set title 'effort'
plot 'distribution_fprl.csv' using (1):22 with boxplot lc 1, 'distribution_fprl.csv' using (1 + 0.3*($2/96.0 - 0.5)):22 with points pt 7 ps 0.4 lc 1, 'distribution_dprl.csv' using (2):22 with boxplot lc 2, 'distribution_dprl.csv' using (2 + 0.3*($2/96.0 - 0.5)):22 with points pt 7 ps 0.4 lc 2, 'distribution_pdprl.csv' using (3):22 with boxplot lc 3, 'distribution_pdprl.csv' using (3 + 0.3*($2/96.0 - 0.5)):22 with points pt 7 ps 0.4 lc 3
unset multiplot
set terminal svg size 1400,1140 noenhanced
set output 'distribution.svg'
set datafile separator ','
set grid ytics
set style fill empty
set boxwidth 0.5
set style boxplot nooutliers
unset key
set xrange [0.4:3.6]
set xtics ('fprl' 1, 'dprl' 2, 'pdprl' 3)
set multiplot layout 3,3 title 'distribution over the scenarios (box: quartiles, whiskers 1.5 IQR; dots: every scenario)'
set title 'chattering_energy'
plot 'distribution_fprl.csv' using (1):24 with boxplot lc 1, 'distribution_fprl.csv' using (1 + 0.3*($2/96.0 - 0.5)):24 with points pt 7 ps 0.4 lc 1, 'distribution_dprl.csv' using (2):24 with boxplot lc 2, 'distribution_dprl.csv' using (2 + 0.3*($2/96.0 - 0.5)):24 with points pt 7 ps 0.4 lc 2, 'distribution_pdprl.csv' using (3):24 with boxplot lc 3, 'distribution_pdprl.csv' using (3 + 0.3*($2/96.0 - 0.5)):24 with points pt 7 ps 0.4 lc 3
set title 'settling_time_x1'
plot 'distribution_fprl.csv' using (1):5 with boxplot lc 1, 'distribution_fprl.csv' using (1 + 0.3*($2/96.0 - 0.5)):5 with points pt 7 ps 0.4 lc 1, 'distribution_dprl.csv' using (2):5 with boxplot lc 2, 'distribution_dprl.csv' using (2 + 0.3*($2/96.0 - 0.5)):5 with points pt 7 ps 0.4 lc 2, 'distribution_pdprl.csv' using (3):5 with boxplot lc 3, 'distribution_pdprl.csv' using (3 + 0.3*($2/96.0 - 0.5)):5 with points pt 7 ps 0.4 lc 3
set title 'settling_time_x3'
plot 'distribution_fprl.csv' using (1):7 with boxplot lc 1, 'distribution_fprl.csv' using (1 + 0.3*($2/96.0 - 0.5)):7 with points pt 7 ps 0.4 lc 1, 'distribution_dprl.csv' using (2):7 with boxplot lc 2, 'distribution_dprl.csv' using (2 + 0.3*($2/96.0 - 0.5)):7 with points pt 7 ps 0.4 lc 2, 'distribution_pdprl.csv' using (3):7 with boxplot lc 3, 'distribution_pdprl.csv' using (3 + 0.3*($2/96.0 - 0.5)):7 with points pt 7 ps 0.4 lc 3
set title 'overshoot_x1'
plot 'distribution_fprl.csv' using (1):9 with boxplot lc 1, 'distribution_fprl.csv' using (1 + 0.3*($2/96.0 - 0.5)):9 with points pt 7 ps 0.4 lc 1, 'distribution_dprl.csv' using (2):9 with boxplot lc 2, 'distribution_dprl.csv' using (2 + 0.3*($2/96.0 - 0.5)):9 with points pt 7 ps 0.4 lc 2, 'distribution_pdprl.csv' using (3):9 with boxplot lc 3, 'distribution_pdprl.csv' using (3 + 0.3*($2/96.0 - 0.5)):9 with points pt 7 ps 0.4 lc 3
set title 'chattering_tv'
plot 'distribution_fprl.csv' using (1):25 with boxplot lc 1, 'distribution_fprl.csv' using (1 + 0.3*($2/96.0 - 0.5)):25 with points pt 7 ps 0.4 lc 1, 'distribution_dprl.csv' using (2):25 with boxplot lc 2, 'distribution_dprl.csv' using (2 + 0.3*($2/96.0 - 0.5)):25 with points pt 7 ps 0.4 lc 2, 'distribution_pdprl.csv' using (3):25 with boxplot lc 3, 'distribution_pdprl.csv' using (3 + 0.3*($2/96.0 - 0.5)):25 with points pt 7 ps 0.4 lc 3
set title 'max_abs_u'
plot 'distribution_fprl.csv' using (1):23 with boxplot lc 1, 'distribution_fprl.csv' using (1 + 0.3*($2/96.0 - 0.5)):23 with points pt 7 ps 0.4 lc 1, 'distribution_dprl.csv' using (2):23 with boxplot lc 2, 'distribution_dprl.csv' using (2 + 0.3*($2/96.0 - 0.5)):23 with points pt 7 ps 0.4 lc 2, 'distribution_pdprl.csv' using (3):23 with boxplot lc 3, 'distribution_pdprl.csv' using (3 + 0.3*($2/96.0 - 0.5)):23 with points pt 7 ps 0.4 lc 3
set title 'effort'
plot 'distribution_fprl.csv' using (1):22 with boxplot lc 1, 'distribution_fprl.csv' using (1 + 0.3*($2/96.0 - 0.5)):22 with points pt 7 ps 0.4 lc 1, 'distribution_dprl.csv' using (2):22 with boxplot lc 2, 'distribution_dprl.csv' using (2 + 0.3*($2/96.0 - 0.5)):22 with points pt 7 ps 0.4 lc 2, 'distribution_pdprl.csv' using (3):22 with boxplot lc 3, 'distribution_pdprl.csv' using (3 + 0.3*($2/96.0 - 0.5)):22 with points pt 7 ps 0.4 lc 3
unset multiplot
unset output
