# Chapter 07: the normal in the band cells round a circle of radius 0.2 (book/plots/07-circle.toml), by finite
# differences (obstacle_gradient = fd, the paper's) and analytic, against the circle's exact normal,
# at 32^2, 64^2 and 128^2 (data/07-normals-<mode>-<n>: --steps 0 dumps; 07-normals.py computes the
# angles from the dumps and the scene's circle).
scene = 'book/plots/07-circle.toml'
normals(mode) = '< python3 book/plots/07-normals.py '.scene.' '.data.'/07-normals-'.mode.'-32 '.data.'/07-normals-'.mode.'-64 '.data.'/07-normals-'.mode.'-128'
set xlabel "cells across the box"
set ylabel "angle from the exact normal (degrees)"
set logscale xy
set format y "10^{%L}"
set xtics ("32" 32, "64" 64, "128" 128)
set xrange [26:156]
set key right center
plot normals('fd') using (column('n')):(column('mean_deg')) with linespoints linetype 1 title "fd, mean over the band", \
     normals('fd') using (column('n')):(column('max_deg')) with linespoints linetype 1 dashtype 2 pointtype 6 title "fd, largest", \
     normals('analytic') using (column('n')):(column('mean_deg')) with linespoints linetype 2 title "analytic, mean", \
     normals('analytic') using (column('n')):(column('max_deg')) with linespoints linetype 2 dashtype 2 pointtype 4 title "analytic, largest"
