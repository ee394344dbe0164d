# Drawn by soc; edit and run `gnuplot compare_sweep.gp` in this folder to restyle.
set terminal svg size 960,540 dynamic enhanced font 'DejaVu Sans,12' background rgb 'white'
set output 'compare_sweep.svg'
set logscale xy
set xlabel 'main parameter / its default'
set ylabel 'mean steps per epoch after the change'
set key outside right box
set grid lc rgb '#dddddd'
plot 'sweep.dat' index 0 using 1:2:3:4 with yerrorlines lw 2 pt 7 lc rgb '#c0392b' title 'annealed-0.05', 'sweep.dat' index 1 using 1:2:3:4 with yerrorlines lw 2 pt 7 lc rgb '#2471a3' title 'dyna-q+', 'sweep.dat' index 2 using 1:2:3:4 with yerrorlines lw 2 pt 7 lc rgb '#229954' title 'epsilon-greedy', 'sweep.dat' index 3 using 1:2:3:4 with yerrorlines lw 2 pt 7 lc rgb '#8e44ad' title 'frustration', 'sweep.dat' index 4 using 1:2:3:4 with yerrorlines lw 2 pt 7 lc rgb '#d68910' title 'meta', 'sweep.dat' index 5 using 1:2:3:4 with yerrorlines lw 2 pt 7 lc rgb '#17a589' title 'meta-simple', 'sweep.dat' index 6 using 1:2:3:4 with yerrorlines lw 2 pt 7 lc rgb '#5d6d7e' title 'vdbe'

unset output
reset
set terminal pngcairo size 960,540 enhanced font 'DejaVu Sans,10' background rgb 'white'
set output 'compare_sweep.png'
set logscale xy
set xlabel 'main parameter / its default'
set ylabel 'mean steps per epoch after the change'
set key outside right box
set grid lc rgb '#dddddd'
plot 'sweep.dat' index 0 using 1:2:3:4 with yerrorlines lw 2 pt 7 lc rgb '#c0392b' title 'annealed-0.05', 'sweep.dat' index 1 using 1:2:3:4 with yerrorlines lw 2 pt 7 lc rgb '#2471a3' title 'dyna-q+', 'sweep.dat' index 2 using 1:2:3:4 with yerrorlines lw 2 pt 7 lc rgb '#229954' title 'epsilon-greedy', 'sweep.dat' index 3 using 1:2:3:4 with yerrorlines lw 2 pt 7 lc rgb '#8e44ad' title 'frustration', 'sweep.dat' index 4 using 1:2:3:4 with yerrorlines lw 2 pt 7 lc rgb '#d68910' title 'meta', 'sweep.dat' index 5 using 1:2:3:4 with yerrorlines lw 2 pt 7 lc rgb '#17a589' title 'meta-simple', 'sweep.dat' index 6 using 1:2:3:4 with yerrorlines lw 2 pt 7 lc rgb '#5d6d7e' title 'vdbe'

unset output
