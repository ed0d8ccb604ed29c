# Chapter 03: what the one pass gives up for its speed. From bench/03.csv, the gas-only rows
# one-pass, one-pass-cubic, split and jacobi-10/20/40 in fp32 at the size that has a fixed run (128^2 in quick
# mode, the book's): each solver stepped the same balanced Taylor-Green vortex for the same time.
#   left   the divergence left at the end (divergence_l2) against GPU ms per step, log-log
#   right  the enstrophy kept (enstrophy_retained: at the end over the start) against GPU ms
# Each point is labelled with its solver (on the left one-pass above its point; on the right
# jacobi-10 below and jacobi-20 above: those points can lie close together). Rows without a fixed run have '-' (missing): they drop out.

gasRow(value) = (strcol('precision') eq 'fp32' && (strcol('config') eq 'one-pass' || strcol('config') eq 'one-pass-cubic' || strcol('config') eq 'split' || \
                 strstrt(strcol('config'), 'jacobi-') == 1)) ? value : NaN
only(name, value) = strcol('config') eq name ? value : NaN
file = bench.'/03.csv'
stats file using (gasRow(column('size'))):(gasRow(column('enstrophy_retained'))) nooutput prefix 'run'
if (run_min_x != run_max_x) { print "03-accuracy-cost.gp: the fixed runs of bench/03.csv should share one grid size"; exit status 1 }

set multiplot layout 1,2
set logscale x
set xlabel sprintf("GPU ms per step on %d² (quick mode)", run_min_x)
set key off
set offsets graph 0.05, graph 0.35, graph 0.12, graph 0.12

set logscale y
set format y "10^{%T}"
set ylabel "divergence L2 at the end of the run"
left(name) = only(name, gasRow(column('divergence_l2')))
jacobiDivergence(value) = strstrt(strcol('config'), 'jacobi-') == 1 ? gasRow(value) : NaN
plot file using (gasRow(column('step_ms'))):(gasRow(column('divergence_l2'))) with points linetype 1 pointsize 1.4, \
     ''   using (only('one-pass', gasRow(column('step_ms')))):(left('one-pass')):(strcol('config')) with labels center offset 0,1.2, \
     ''   using (only('split', gasRow(column('step_ms')))):(left('split')):(strcol('config')) with labels left offset 1,0, \
     ''   using (only('one-pass-cubic', gasRow(column('step_ms')))):(left('one-pass-cubic')):(strcol('config')) with labels center offset 0,-1.2, \
     ''   using (jacobiDivergence(column('step_ms'))):(jacobiDivergence(column('divergence_l2'))):(strcol('config')) with labels left offset 1,0

unset logscale y
set format y "%g"
set ylabel "enstrophy kept (end / start)"
kept(name) = only(name, gasRow(column('enstrophy_retained')))
plot file using (gasRow(column('step_ms'))):(gasRow(column('enstrophy_retained'))) with points linetype 2 pointsize 1.4, \
     ''   using (only('one-pass', gasRow(column('step_ms')))):(kept('one-pass')):(strcol('config')) with labels left offset 1,0, \
     ''   using (only('one-pass-cubic', gasRow(column('step_ms')))):(kept('one-pass-cubic')):(strcol('config')) with labels left offset 1,0, \
     ''   using (only('split', gasRow(column('step_ms')))):(kept('split')):(strcol('config')) with labels left offset 1,0, \
     ''   using (only('jacobi-10', gasRow(column('step_ms')))):(kept('jacobi-10')):(strcol('config')) with labels center offset 0,-1.2, \
     ''   using (only('jacobi-20', gasRow(column('step_ms')))):(kept('jacobi-20')):(strcol('config')) with labels center offset 0,1.2, \
     ''   using (only('jacobi-40', gasRow(column('step_ms')))):(kept('jacobi-40')):(strcol('config')) with labels left offset 1,0
unset multiplot
