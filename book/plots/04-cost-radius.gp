# Chapter 04: what a splat costs against its radius. bench/04.csv, the uniform layout at 16,384
# particles on 256² (the radii both modes of the benchmark run): one line per method,
#   x  the splat radius l in cells (1 to 5)
#   y  GPU ms of one splat, the accumulation pass alone (splat_ms), log scale
# The rasterizer shades (2l + 1)² fragments a particle and the atomics add into about π l²
# cells, so both grow like l² once the work per particle outweighs its fixed cost; the gather
# pays for its sort at every radius, and its sum grows with the bins a cell reads. The dashed
# line is the plain CPU loop timed beside them (its wall time: it has no GPU time).

# The rows of other methods, counts or radii are NaN: read as missing, so that each line joins
# its own points across them (a '-' cell, style.gp's other missing mark, is only in columns a line does not read).
set datafile missing NaN
at(m) = (strcol('layout') eq 'uniform' && column('particles') == 16384 && strcol('method') eq m) ? column('splat_ms') : NaN
wall(m) = (strcol('layout') eq 'uniform' && column('particles') == 16384 && strcol('method') eq m) ? column('splat_wall_ms') : NaN

set xlabel "splat radius l (cells); 16,384 particles, uniform, on 256²"
set ylabel "ms per splat (log scale)"
set logscale y
set xrange [0.7:5.3]
set xtics 1
set key top left
plot bench.'/04.csv' using (column('radius')):(at('rasterizer')) with linespoints linetype 1 title 'rasterizer', \
     '' using (column('radius')):(at('atomics-float')) with linespoints linetype 2 title 'float atomics', \
     '' using (column('radius')):(at('atomics-fixed')) with linespoints linetype 3 title 'fixed-point atomics', \
     '' using (column('radius')):(at('gather')) with linespoints linetype 4 title 'gather (sort included)', \
     '' using (column('radius')):(wall('cpu-loop')) with linespoints linetype 5 dashtype 2 title 'the CPU loop (wall)'
