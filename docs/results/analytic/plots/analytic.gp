# Drawn by qmcrad-study; run in this directory: gnuplot analytic.gp
set terminal pngcairo size 900,600 enhanced font 'sans,11'
set grid
set key outside right

set output "../analytic-cube-error.png"
set title "cube: {/Symbol Ds} over N (furnace, M = 29)"
set xlabel "paths N"
set ylabel "{/Symbol Ds}"
set logscale x
set format x '10^{%L}'
set logscale y
set format y '10^{%L}'
plot "analytic-0.dat" index 0 using 1:2 with linespoints linecolor 1 linewidth 2 title "lcg truncated", "analytic-0.dat" index 1 using 1:2 with linespoints linecolor 2 linewidth 2 title "icg truncated", "analytic-0.dat" index 2 using 1:2 with linespoints linecolor 3 linewidth 2 title "halton truncated", "analytic-0.dat" index 3 using 1:2 with linespoints linecolor 4 linewidth 2 title "faure truncated", "analytic-0.dat" index 4 using 1:2 with linespoints linecolor 5 linewidth 2 title "sobol truncated", "analytic-0.dat" index 5 using 1:2 with linespoints linecolor 6 linewidth 2 title "sobol-owen truncated", "analytic-0.dat" index 6 using 1:2 with linespoints dashtype 2 linecolor 1 linewidth 2 title "lcg roulette", "analytic-0.dat" index 7 using 1:2 with linespoints dashtype 2 linecolor 2 linewidth 2 title "icg roulette", "analytic-0.dat" index 8 using 1:2 with linespoints dashtype 2 linecolor 3 linewidth 2 title "halton roulette", "analytic-0.dat" index 9 using 1:2 with linespoints dashtype 2 linecolor 4 linewidth 2 title "faure roulette", "analytic-0.dat" index 10 using 1:2 with linespoints dashtype 2 linecolor 5 linewidth 2 title "sobol roulette", "analytic-0.dat" index 11 using 1:2 with linespoints dashtype 2 linecolor 6 linewidth 2 title "sobol-owen roulette"

set output "../analytic-cube-time.png"
set title "cube: {/Symbol Ds} over seconds (2 threads)"
set xlabel "seconds"
set ylabel "{/Symbol Ds}"
set logscale x
set format x '10^{%L}'
set logscale y
set format y '10^{%L}'
plot "analytic-1.dat" index 0 using 1:2 with linespoints linecolor 1 linewidth 2 title "lcg truncated", "analytic-1.dat" index 1 using 1:2 with linespoints linecolor 2 linewidth 2 title "icg truncated", "analytic-1.dat" index 2 using 1:2 with linespoints linecolor 3 linewidth 2 title "halton truncated", "analytic-1.dat" index 3 using 1:2 with linespoints linecolor 4 linewidth 2 title "faure truncated", "analytic-1.dat" index 4 using 1:2 with linespoints linecolor 5 linewidth 2 title "sobol truncated", "analytic-1.dat" index 5 using 1:2 with linespoints linecolor 6 linewidth 2 title "sobol-owen truncated", "analytic-1.dat" index 6 using 1:2 with linespoints dashtype 2 linecolor 1 linewidth 2 title "lcg roulette", "analytic-1.dat" index 7 using 1:2 with linespoints dashtype 2 linecolor 2 linewidth 2 title "icg roulette", "analytic-1.dat" index 8 using 1:2 with linespoints dashtype 2 linecolor 3 linewidth 2 title "halton roulette", "analytic-1.dat" index 9 using 1:2 with linespoints dashtype 2 linecolor 4 linewidth 2 title "faure roulette", "analytic-1.dat" index 10 using 1:2 with linespoints dashtype 2 linecolor 5 linewidth 2 title "sobol roulette", "analytic-1.dat" index 11 using 1:2 with linespoints dashtype 2 linecolor 6 linewidth 2 title "sobol-owen roulette"

set output "../analytic-living-room-error.png"
set title "living-room: {/Symbol Ds} over N (furnace, M = 29)"
set xlabel "paths N"
set ylabel "{/Symbol Ds}"
set logscale x
set format x '10^{%L}'
set logscale y
set format y '10^{%L}'
plot "analytic-2.dat" index 0 using 1:2 with linespoints linecolor 1 linewidth 2 title "lcg truncated", "analytic-2.dat" index 1 using 1:2 with linespoints linecolor 2 linewidth 2 title "icg truncated", "analytic-2.dat" index 2 using 1:2 with linespoints linecolor 3 linewidth 2 title "halton truncated", "analytic-2.dat" index 3 using 1:2 with linespoints linecolor 4 linewidth 2 title "faure truncated", "analytic-2.dat" index 4 using 1:2 with linespoints linecolor 5 linewidth 2 title "sobol truncated", "analytic-2.dat" index 5 using 1:2 with linespoints linecolor 6 linewidth 2 title "sobol-owen truncated", "analytic-2.dat" index 6 using 1:2 with linespoints dashtype 2 linecolor 1 linewidth 2 title "lcg roulette", "analytic-2.dat" index 7 using 1:2 with linespoints dashtype 2 linecolor 2 linewidth 2 title "icg roulette", "analytic-2.dat" index 8 using 1:2 with linespoints dashtype 2 linecolor 3 linewidth 2 title "halton roulette", "analytic-2.dat" index 9 using 1:2 with linespoints dashtype 2 linecolor 4 linewidth 2 title "faure roulette", "analytic-2.dat" index 10 using 1:2 with linespoints dashtype 2 linecolor 5 linewidth 2 title "sobol roulette", "analytic-2.dat" index 11 using 1:2 with linespoints dashtype 2 linecolor 6 linewidth 2 title "sobol-owen roulette"

set output "../analytic-living-room-time.png"
set title "living-room: {/Symbol Ds} over seconds (2 threads)"
set xlabel "seconds"
set ylabel "{/Symbol Ds}"
set logscale x
set format x '10^{%L}'
set logscale y
set format y '10^{%L}'
plot "analytic-3.dat" index 0 using 1:2 with linespoints linecolor 1 linewidth 2 title "lcg truncated", "analytic-3.dat" index 1 using 1:2 with linespoints linecolor 2 linewidth 2 title "icg truncated", "analytic-3.dat" index 2 using 1:2 with linespoints linecolor 3 linewidth 2 title "halton truncated", "analytic-3.dat" index 3 using 1:2 with linespoints linecolor 4 linewidth 2 title "faure truncated", "analytic-3.dat" index 4 using 1:2 with linespoints linecolor 5 linewidth 2 title "sobol truncated", "analytic-3.dat" index 5 using 1:2 with linespoints linecolor 6 linewidth 2 title "sobol-owen truncated", "analytic-3.dat" index 6 using 1:2 with linespoints dashtype 2 linecolor 1 linewidth 2 title "lcg roulette", "analytic-3.dat" index 7 using 1:2 with linespoints dashtype 2 linecolor 2 linewidth 2 title "icg roulette", "analytic-3.dat" index 8 using 1:2 with linespoints dashtype 2 linecolor 3 linewidth 2 title "halton roulette", "analytic-3.dat" index 9 using 1:2 with linespoints dashtype 2 linecolor 4 linewidth 2 title "faure roulette", "analytic-3.dat" index 10 using 1:2 with linespoints dashtype 2 linecolor 5 linewidth 2 title "sobol roulette", "analytic-3.dat" index 11 using 1:2 with linespoints dashtype 2 linecolor 6 linewidth 2 title "sobol-owen roulette"

set output "../analytic-office-error.png"
set title "office: {/Symbol Ds} over N (furnace, M = 29)"
set xlabel "paths N"
set ylabel "{/Symbol Ds}"
set logscale x
set format x '10^{%L}'
set logscale y
set format y '10^{%L}'
plot "analytic-4.dat" index 0 using 1:2 with linespoints linecolor 1 linewidth 2 title "lcg truncated", "analytic-4.dat" index 1 using 1:2 with linespoints linecolor 2 linewidth 2 title "icg truncated", "analytic-4.dat" index 2 using 1:2 with linespoints linecolor 3 linewidth 2 title "halton truncated", "analytic-4.dat" index 3 using 1:2 with linespoints linecolor 4 linewidth 2 title "faure truncated", "analytic-4.dat" index 4 using 1:2 with linespoints linecolor 5 linewidth 2 title "sobol truncated", "analytic-4.dat" index 5 using 1:2 with linespoints linecolor 6 linewidth 2 title "sobol-owen truncated", "analytic-4.dat" index 6 using 1:2 with linespoints dashtype 2 linecolor 1 linewidth 2 title "lcg roulette", "analytic-4.dat" index 7 using 1:2 with linespoints dashtype 2 linecolor 2 linewidth 2 title "icg roulette", "analytic-4.dat" index 8 using 1:2 with linespoints dashtype 2 linecolor 3 linewidth 2 title "halton roulette", "analytic-4.dat" index 9 using 1:2 with linespoints dashtype 2 linecolor 4 linewidth 2 title "faure roulette", "analytic-4.dat" index 10 using 1:2 with linespoints dashtype 2 linecolor 5 linewidth 2 title "sobol roulette", "analytic-4.dat" index 11 using 1:2 with linespoints dashtype 2 linecolor 6 linewidth 2 title "sobol-owen roulette"

set output "../analytic-office-time.png"
set title "office: {/Symbol Ds} over seconds (2 threads)"
set xlabel "seconds"
set ylabel "{/Symbol Ds}"
set logscale x
set format x '10^{%L}'
set logscale y
set format y '10^{%L}'
plot "analytic-5.dat" index 0 using 1:2 with linespoints linecolor 1 linewidth 2 title "lcg truncated", "analytic-5.dat" index 1 using 1:2 with linespoints linecolor 2 linewidth 2 title "icg truncated", "analytic-5.dat" index 2 using 1:2 with linespoints linecolor 3 linewidth 2 title "halton truncated", "analytic-5.dat" index 3 using 1:2 with linespoints linecolor 4 linewidth 2 title "faure truncated", "analytic-5.dat" index 4 using 1:2 with linespoints linecolor 5 linewidth 2 title "sobol truncated", "analytic-5.dat" index 5 using 1:2 with linespoints linecolor 6 linewidth 2 title "sobol-owen truncated", "analytic-5.dat" index 6 using 1:2 with linespoints dashtype 2 linecolor 1 linewidth 2 title "lcg roulette", "analytic-5.dat" index 7 using 1:2 with linespoints dashtype 2 linecolor 2 linewidth 2 title "icg roulette", "analytic-5.dat" index 8 using 1:2 with linespoints dashtype 2 linecolor 3 linewidth 2 title "halton roulette", "analytic-5.dat" index 9 using 1:2 with linespoints dashtype 2 linecolor 4 linewidth 2 title "faure roulette", "analytic-5.dat" index 10 using 1:2 with linespoints dashtype 2 linecolor 5 linewidth 2 title "sobol roulette", "analytic-5.dat" index 11 using 1:2 with linespoints dashtype 2 linecolor 6 linewidth 2 title "sobol-owen roulette"

set output "../analytic-teapot-box-error.png"
set title "teapot-box: {/Symbol Ds} over N (furnace, M = 29)"
set xlabel "paths N"
set ylabel "{/Symbol Ds}"
set logscale x
set format x '10^{%L}'
set logscale y
set format y '10^{%L}'
plot "analytic-6.dat" index 0 using 1:2 with linespoints linecolor 1 linewidth 2 title "lcg truncated", "analytic-6.dat" index 1 using 1:2 with linespoints linecolor 2 linewidth 2 title "icg truncated", "analytic-6.dat" index 2 using 1:2 with linespoints linecolor 3 linewidth 2 title "halton truncated", "analytic-6.dat" index 3 using 1:2 with linespoints linecolor 4 linewidth 2 title "faure truncated", "analytic-6.dat" index 4 using 1:2 with linespoints linecolor 5 linewidth 2 title "sobol truncated", "analytic-6.dat" index 5 using 1:2 with linespoints linecolor 6 linewidth 2 title "sobol-owen truncated", "analytic-6.dat" index 6 using 1:2 with linespoints dashtype 2 linecolor 1 linewidth 2 title "lcg roulette", "analytic-6.dat" index 7 using 1:2 with linespoints dashtype 2 linecolor 2 linewidth 2 title "icg roulette", "analytic-6.dat" index 8 using 1:2 with linespoints dashtype 2 linecolor 3 linewidth 2 title "halton roulette", "analytic-6.dat" index 9 using 1:2 with linespoints dashtype 2 linecolor 4 linewidth 2 title "faure roulette", "analytic-6.dat" index 10 using 1:2 with linespoints dashtype 2 linecolor 5 linewidth 2 title "sobol roulette", "analytic-6.dat" index 11 using 1:2 with linespoints dashtype 2 linecolor 6 linewidth 2 title "sobol-owen roulette"

set output "../analytic-teapot-box-time.png"
set title "teapot-box: {/Symbol Ds} over seconds (2 threads)"
set xlabel "seconds"
set ylabel "{/Symbol Ds}"
set logscale x
set format x '10^{%L}'
set logscale y
set format y '10^{%L}'
plot "analytic-7.dat" index 0 using 1:2 with linespoints linecolor 1 linewidth 2 title "lcg truncated", "analytic-7.dat" index 1 using 1:2 with linespoints linecolor 2 linewidth 2 title "icg truncated", "analytic-7.dat" index 2 using 1:2 with linespoints linecolor 3 linewidth 2 title "halton truncated", "analytic-7.dat" index 3 using 1:2 with linespoints linecolor 4 linewidth 2 title "faure truncated", "analytic-7.dat" index 4 using 1:2 with linespoints linecolor 5 linewidth 2 title "sobol truncated", "analytic-7.dat" index 5 using 1:2 with linespoints linecolor 6 linewidth 2 title "sobol-owen truncated", "analytic-7.dat" index 6 using 1:2 with linespoints dashtype 2 linecolor 1 linewidth 2 title "lcg roulette", "analytic-7.dat" index 7 using 1:2 with linespoints dashtype 2 linecolor 2 linewidth 2 title "icg roulette", "analytic-7.dat" index 8 using 1:2 with linespoints dashtype 2 linecolor 3 linewidth 2 title "halton roulette", "analytic-7.dat" index 9 using 1:2 with linespoints dashtype 2 linecolor 4 linewidth 2 title "faure roulette", "analytic-7.dat" index 10 using 1:2 with linespoints dashtype 2 linecolor 5 linewidth 2 title "sobol roulette", "analytic-7.dat" index 11 using 1:2 with linespoints dashtype 2 linecolor 6 linewidth 2 title "sobol-owen roulette"
