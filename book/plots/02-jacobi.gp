# Chapter 02: what a divergence-free velocity costs. From bench/02.csv (the benchmark's quick
# mode), the rows `explicit` and `jacobi-M`: one step from the same developed state with M
# Jacobi iterations after the explicit pressure, at 128^2 and 256^2, and the row `cg`, the same
# step's velocity projected exactly by the CPU's conjugate gradient:
#   left   divergence_l2 after the step against M (log-log; M = 0 drawn at the left edge),
#          CG's divergence as a dashed line of the same colour
#   right  GPU ms per whole step against M, CG's CPU ms for its solve as a dashed line
# The x axis is logarithmic, so M = 0 (the explicit pressure alone) is drawn at x = 2.5, marked 0.

iterations(m) = m == 0 ? 2.5 : m
isJacobi(c) = c eq 'explicit' || strstrt(c, 'jacobi-') == 1
jacobiRow(n, value) = (isJacobi(strcol('config')) && column('size') == n) ? value : NaN
cgRow(n, value) = (strcol('config') eq 'cg' && column('size') == n) ? value : NaN

file = bench.'/02.csv'
stats file using (cgRow(128, column('divergence_l2'))) nooutput prefix 'cg128'
stats file using (cgRow(256, column('divergence_l2'))) nooutput prefix 'cg256'
stats file using (cgRow(128, column('cpu_ms'))) nooutput prefix 'cgms128'
stats file using (cgRow(256, column('cpu_ms'))) nooutput prefix 'cgms256'

set multiplot layout 1,2
set logscale xy
set xrange [2:200]
set xtics ("0" 2.5, "5" 5, "10" 10, "20" 20, "40" 40, "80" 80, "160" 160)
set format y "10^{%T}"
set xlabel "Jacobi iterations after the explicit pressure"

set ylabel "divergence L2 after the step"
set key center right
plot file using (iterations(column('jacobi'))):(jacobiRow(128, column('divergence_l2'))) with linespoints linetype 1 title "Jacobi, 128²", \
     ''   using (iterations(column('jacobi'))):(jacobiRow(256, column('divergence_l2'))) with linespoints linetype 2 title "Jacobi, 256²", \
     cg128_min with lines linetype 1 dashtype 2 title "CG, 128²", \
     cg256_min with lines linetype 2 dashtype 2 title "CG, 256²"

set ylabel "ms per step (GPU), CG: ms per solve (CPU)"
set format y "%g"
set key bottom right
plot file using (iterations(column('jacobi'))):(jacobiRow(128, column('step_ms'))) with linespoints linetype 1 title "Jacobi, 128²", \
     ''   using (iterations(column('jacobi'))):(jacobiRow(256, column('step_ms'))) with linespoints linetype 2 title "Jacobi, 256²", \
     cgms128_min with lines linetype 1 dashtype 2 title "CG (CPU), 128²", \
     cgms256_min with lines linetype 2 dashtype 2 title "CG (CPU), 256²"
unset multiplot
