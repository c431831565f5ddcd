# Drawn by qmcrad-study; run in this directory: gnuplot analytic.gp
set terminal pngcairo size 900,600 enhanced font 'sans,11'
set grid
set key outside right

set output "../analytic-cornell-box-error.png"
set title "cornell-box: {/Symbol Ds} over N (furnace, M = 29)"
set xlabel "paths N"
set ylabel "{/Symbol Ds}"
set logscale x
set format x '10^{%L}'
set logscale y
set format y '10^{%L}'
plot "analytic-0.dat" index 0 using 1:2 with linespoints linecolor 1 linewidth 2 title "lcg", "analytic-0.dat" index 1 using 1:2 with linespoints linecolor 2 linewidth 2 title "sobol"

set output "../analytic-cornell-box-time.png"
set title "cornell-box: {/Symbol Ds} over seconds (2 threads)"
set xlabel "seconds"
set ylabel "{/Symbol Ds}"
set logscale x
set format x '10^{%L}'
set logscale y
set format y '10^{%L}'
plot "analytic-1.dat" index 0 using 1:2 with linespoints linecolor 1 linewidth 2 title "lcg", "analytic-1.dat" index 1 using 1:2 with linespoints linecolor 2 linewidth 2 title "sobol"
