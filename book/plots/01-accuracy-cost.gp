# Chapter 01: what accuracy costs. One point per scheme, limiter, precision and sampling that the
# benchmark ran Zalesak's revolution for (bench/01.csv; its quick mode, the book's, runs fp32
# with bilinear sampling only, one point per scheme):
#   x  GPU ms per whole step (step_ms) on the grid of the accuracy run, log scale
#   y  L1 error after one revolution (l1_error, sum |phi - phi0| dx^2; the disk's area is 0.058)
# Rows without an accuracy run have '-' there, which style.gp reads as missing: they drop out.

scheme(s) = s eq 'semi-lagrangian' ? 'semi-Lagrangian' : s eq 'maccormack' ? 'MacCormack' : s eq 'bfecc' ? 'BFECC' : s
limiter(l) = l eq 'on' ? ', limited' : l eq 'off' ? ', unlimited' : ''
variant(p, s) = (p eq 'fp32' ? '' : ' '.p) . (s eq 'bilinear' ? '' : ' '.s)
label(row) = scheme(strcol('scheme')) . limiter(strcol('limiter')) . variant(strcol('precision'), strcol('sampling'))  # row: unused (a gnuplot function needs an argument)

stats bench.'/01.csv' using (column('size')):(column('l1_error')) nooutput prefix 'acc'
if (acc_min_x != acc_max_x) { print "01-accuracy-cost.gp: the accuracy rows of bench/01.csv should share one grid size"; exit status 1 }

set xlabel sprintf("GPU ms per step on %d² (benchmark, quick mode), log scale", acc_min_x)
set ylabel "L1 error after one revolution"
set logscale x
set yrange [0:*]
set offsets graph 0.1, graph 0.25, graph 0.15, 0
set key off
plot bench.'/01.csv' using (column('step_ms')):(column('l1_error')) with points linetype 1 pointsize 1.6, \
     '' using (column('step_ms')):(column('l1_error')):(label(0)) with labels left offset 1.2,0
