# Drawn by qmcrad-study; run in this directory: gnuplot termination.gp
set terminal pngcairo size 900,600 enhanced font 'sans,11'
set grid
set key outside right

set output "../termination-cube.png"
set title "cube: paths to terminate over {/Symbol e} (T = 2)"
set xlabel "{/Symbol e}"
set ylabel "paths"
set logscale x
set format x '10^{%L}'
set logscale y
set format y '10^{%L}'
plot "termination-0.dat" index 0 using 1:2 with linespoints linecolor 1 linewidth 2 title "lcg M = 6", "termination-0.dat" index 1 using 1:2 with linespoints linecolor 2 linewidth 2 title "icg M = 6", "termination-0.dat" index 2 using 1:2 with linespoints linecolor 3 linewidth 2 title "halton M = 6", "termination-0.dat" index 3 using 1:2 with linespoints linecolor 4 linewidth 2 title "faure M = 6", "termination-0.dat" index 4 using 1:2 with linespoints linecolor 5 linewidth 2 title "sobol M = 6", "termination-0.dat" index 5 using 1:2 with linespoints linecolor 6 linewidth 2 title "sobol-owen M = 6", "termination-0.dat" index 6 using 1:2 with linespoints dashtype 2 linecolor 1 linewidth 2 title "lcg M = auto", "termination-0.dat" index 7 using 1:2 with linespoints dashtype 2 linecolor 2 linewidth 2 title "icg M = auto", "termination-0.dat" index 8 using 1:2 with linespoints dashtype 2 linecolor 3 linewidth 2 title "halton M = auto", "termination-0.dat" index 9 using 1:2 with linespoints dashtype 2 linecolor 4 linewidth 2 title "faure M = auto", "termination-0.dat" index 10 using 1:2 with linespoints dashtype 2 linecolor 5 linewidth 2 title "sobol M = auto", "termination-0.dat" index 11 using 1:2 with linespoints dashtype 2 linecolor 6 linewidth 2 title "sobol-owen M = auto"

set output "../termination-living-room.png"
set title "living-room: paths to terminate over {/Symbol e} (T = 2)"
set xlabel "{/Symbol e}"
set ylabel "paths"
set logscale x
set format x '10^{%L}'
set logscale y
set format y '10^{%L}'
plot "termination-1.dat" index 0 using 1:2 with linespoints linecolor 1 linewidth 2 title "lcg M = 6", "termination-1.dat" index 1 using 1:2 with linespoints linecolor 2 linewidth 2 title "icg M = 6", "termination-1.dat" index 2 using 1:2 with linespoints linecolor 3 linewidth 2 title "halton M = 6", "termination-1.dat" index 3 using 1:2 with linespoints linecolor 4 linewidth 2 title "faure M = 6", "termination-1.dat" index 4 using 1:2 with linespoints linecolor 5 linewidth 2 title "sobol M = 6", "termination-1.dat" index 5 using 1:2 with linespoints linecolor 6 linewidth 2 title "sobol-owen M = 6", "termination-1.dat" index 6 using 1:2 with linespoints dashtype 2 linecolor 1 linewidth 2 title "lcg M = auto", "termination-1.dat" index 7 using 1:2 with linespoints dashtype 2 linecolor 2 linewidth 2 title "icg M = auto", "termination-1.dat" index 8 using 1:2 with linespoints dashtype 2 linecolor 3 linewidth 2 title "halton M = auto", "termination-1.dat" index 9 using 1:2 with linespoints dashtype 2 linecolor 4 linewidth 2 title "faure M = auto", "termination-1.dat" index 10 using 1:2 with linespoints dashtype 2 linecolor 5 linewidth 2 title "sobol M = auto", "termination-1.dat" index 11 using 1:2 with linespoints dashtype 2 linecolor 6 linewidth 2 title "sobol-owen M = auto"

set output "../termination-office.png"
set title "office: paths to terminate over {/Symbol e} (T = 2)"
set xlabel "{/Symbol e}"
set ylabel "paths"
set logscale x
set format x '10^{%L}'
set logscale y
set format y '10^{%L}'
plot "termination-2.dat" index 0 using 1:2 with linespoints linecolor 1 linewidth 2 title "lcg M = 6", "termination-2.dat" index 1 using 1:2 with linespoints linecolor 2 linewidth 2 title "icg M = 6", "termination-2.dat" index 2 using 1:2 with linespoints linecolor 3 linewidth 2 title "halton M = 6", "termination-2.dat" index 3 using 1:2 with linespoints linecolor 4 linewidth 2 title "faure M = 6", "termination-2.dat" index 4 using 1:2 with linespoints linecolor 5 linewidth 2 title "sobol M = 6", "termination-2.dat" index 5 using 1:2 with linespoints linecolor 6 linewidth 2 title "sobol-owen M = 6", "termination-2.dat" index 6 using 1:2 with linespoints dashtype 2 linecolor 1 linewidth 2 title "lcg M = auto", "termination-2.dat" index 7 using 1:2 with linespoints dashtype 2 linecolor 2 linewidth 2 title "icg M = auto", "termination-2.dat" index 8 using 1:2 with linespoints dashtype 2 linecolor 3 linewidth 2 title "halton M = auto", "termination-2.dat" index 9 using 1:2 with linespoints dashtype 2 linecolor 4 linewidth 2 title "faure M = auto", "termination-2.dat" index 10 using 1:2 with linespoints dashtype 2 linecolor 5 linewidth 2 title "sobol M = auto", "termination-2.dat" index 11 using 1:2 with linespoints dashtype 2 linecolor 6 linewidth 2 title "sobol-owen M = auto"

set output "../termination-teapot-box.png"
set title "teapot-box: paths to terminate over {/Symbol e} (T = 2)"
set xlabel "{/Symbol e}"
set ylabel "paths"
set logscale x
set format x '10^{%L}'
set logscale y
set format y '10^{%L}'
plot "termination-3.dat" index 0 using 1:2 with linespoints linecolor 1 linewidth 2 title "lcg M = 6", "termination-3.dat" index 1 using 1:2 with linespoints linecolor 2 linewidth 2 title "icg M = 6", "termination-3.dat" index 2 using 1:2 with linespoints linecolor 3 linewidth 2 title "halton M = 6", "termination-3.dat" index 3 using 1:2 with linespoints linecolor 4 linewidth 2 title "faure M = 6", "termination-3.dat" index 4 using 1:2 with linespoints linecolor 5 linewidth 2 title "sobol M = 6", "termination-3.dat" index 5 using 1:2 with linespoints linecolor 6 linewidth 2 title "sobol-owen M = 6", "termination-3.dat" index 6 using 1:2 with linespoints dashtype 2 linecolor 1 linewidth 2 title "lcg M = auto", "termination-3.dat" index 7 using 1:2 with linespoints dashtype 2 linecolor 2 linewidth 2 title "icg M = auto", "termination-3.dat" index 8 using 1:2 with linespoints dashtype 2 linecolor 3 linewidth 2 title "halton M = auto", "termination-3.dat" index 9 using 1:2 with linespoints dashtype 2 linecolor 4 linewidth 2 title "faure M = auto", "termination-3.dat" index 10 using 1:2 with linespoints dashtype 2 linecolor 5 linewidth 2 title "sobol M = auto", "termination-3.dat" index 11 using 1:2 with linespoints dashtype 2 linecolor 6 linewidth 2 title "sobol-owen M = auto"
