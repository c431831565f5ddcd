# Drawn by qmcrad-study; run in this directory: gnuplot render.gp
set terminal pngcairo size 900,600 enhanced font 'sans,11'
set grid
set key outside right

set output "../render-cornell-box.png"
set title "cornell-box: image RMSE over seconds (particle + gather pass)"
set xlabel "seconds"
set ylabel "RMSE, clipped at 1"
set logscale x
set format x '10^{%L}'
set logscale y
set format y '10^{%L}'
plot "render-0.dat" index 0 using 1:2 with linespoints linewidth 2 title "OS 1 SR 4 (N rising)", "render-0.dat" index 1 using 1:2 with linespoints linewidth 2 title "OS 1 SR 16 (N rising)", "render-0.dat" index 2 using 1:2 with linespoints linewidth 2 title "OS 1 SR 64 (N rising)", "render-0.dat" index 3 using 1:2 with linespoints linewidth 2 title "OS 4 SR 4 (N rising)", "render-0.dat" index 4 using 1:2 with linespoints linewidth 2 title "OS 4 SR 16 (N rising)", "render-0.dat" index 5 using 1:2 with linespoints linewidth 2 title "OS 4 SR 64 (N rising)", "render-0.dat" index 6 using 1:2 with linespoints linewidth 2 title "OS 16 SR 4 (N rising)", "render-0.dat" index 7 using 1:2 with linespoints linewidth 2 title "OS 16 SR 16 (N rising)", "render-0.dat" index 8 using 1:2 with linespoints linewidth 2 title "OS 16 SR 64 (N rising)", "render-0.dat" index 9 using 1:2 with linespoints dashtype 2 linewidth 2 title "frontier"

set output "../render-cornell-box-indirect.png"
set title "cornell-box: RMSE of the reflected light alone over seconds"
set xlabel "seconds"
set ylabel "RMSE, indirect"
set logscale x
set format x '10^{%L}'
set logscale y
set format y '10^{%L}'
plot "render-1.dat" index 0 using 1:2 with linespoints linewidth 2 title "OS 1 SR 4 (N rising)", "render-1.dat" index 1 using 1:2 with linespoints linewidth 2 title "OS 1 SR 16 (N rising)", "render-1.dat" index 2 using 1:2 with linespoints linewidth 2 title "OS 1 SR 64 (N rising)", "render-1.dat" index 3 using 1:2 with linespoints linewidth 2 title "OS 4 SR 4 (N rising)", "render-1.dat" index 4 using 1:2 with linespoints linewidth 2 title "OS 4 SR 16 (N rising)", "render-1.dat" index 5 using 1:2 with linespoints linewidth 2 title "OS 4 SR 64 (N rising)", "render-1.dat" index 6 using 1:2 with linespoints linewidth 2 title "OS 16 SR 4 (N rising)", "render-1.dat" index 7 using 1:2 with linespoints linewidth 2 title "OS 16 SR 16 (N rising)", "render-1.dat" index 8 using 1:2 with linespoints linewidth 2 title "OS 16 SR 64 (N rising)"
