# Drawn by qmcrad-study; run in this directory: gnuplot refine.gp
set terminal pngcairo size 900,600 enhanced font 'sans,11'
set grid
set key outside right
