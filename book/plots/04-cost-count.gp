# Chapter 04: what a splat costs against the number of particles. bench/04.csv, the uniform
# layout at the paper's radius, 3 cells, on 256²: one line per method,
#   x  particles (16,384 and 65,536 in the book's quick run; up to 1,048,576 in the full one), log
#   y  GPU ms of one splat (splat_ms), log
# The dashed line with points is the plain CPU loop timed beside them (wall time); the dashed
# line across is chapter 05's budget, 15 ms a splat (30 steps a second with room for the
# rest of the step): a target, read here, never asserted by a test.

# The rows of other methods, counts or radii are NaN: read as missing, so that each line joins
# its own points across them (a '-' cell, style.gp's other missing mark, is only in columns a line does not read).
set datafile missing NaN
at(m) = (strcol('layout') eq 'uniform' && column('radius') == 3 && strcol('method') eq m) ? column('splat_ms') : NaN
wall(m) = (strcol('layout') eq 'uniform' && column('radius') == 3 && strcol('method') eq m) ? column('splat_wall_ms') : NaN

set xlabel "particles (log scale); radius 3 cells, uniform, on 256²"
set ylabel "ms per splat (log scale)"
set logscale xy
set xrange [8000:2000000]
set format x "%.0s%c"
set key bottom right
set arrow from graph 0, first 15 to graph 1, first 15 nohead dashtype 2 linecolor rgb "#555555"
set label "15 ms budget" at graph 0.98, first 15 right offset 0, 0.7 textcolor rgb "#555555"
plot bench.'/04.csv' using (column('particles')):(at('rasterizer')) with linespoints linetype 1 title 'rasterizer', \
     '' using (column('particles')):(at('atomics-float')) with linespoints linetype 2 title 'float atomics', \
     '' using (column('particles')):(at('atomics-fixed')) with linespoints linetype 3 title 'fixed-point atomics', \
     '' using (column('particles')):(at('gather')) with linespoints linetype 4 title 'gather (sort included)', \
     '' using (column('particles')):(wall('cpu-loop')) with linespoints linetype 5 dashtype 2 title 'the CPU loop (wall)'
