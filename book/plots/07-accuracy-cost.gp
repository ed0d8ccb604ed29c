# Chapter 07: the cost of each knob. The benchmark's quick rows (bench/07.csv, 64^2): for each
# fluid, obstacle kind and gradient mode, the median GPU ms of a step (step_ms) against the
# normal's mean error in the band cells (normal_err_mean_deg: the field's gradient against the
# shape's own, degrees); the rows without an obstacle have no error and are left out.
csv = bench.'/07.csv'
is(fluid, gradient) = (strcol('fluid') eq fluid && strcol('gradient') eq gradient && column('moving') == 0)
set xlabel "median GPU ms per step"
set ylabel "mean angle of the normal from the exact one (degrees)"
set key top center
set offsets graph 0.05, graph 0.2, graph 0.25, 0
set yrange [0:*]
plot csv using (is('smoke', 'fd') ? column('step_ms') : NaN):(column('normal_err_mean_deg')) with points linetype 1 title "smoke, fd", \
     csv using (is('smoke', 'analytic') ? column('step_ms') : NaN):(column('normal_err_mean_deg')) with points linetype 1 pointtype 6 title "smoke, analytic", \
     csv using (is('liquid', 'fd') ? column('step_ms') : NaN):(column('normal_err_mean_deg')) with points linetype 2 title "liquid, fd", \
     csv using (is('liquid', 'analytic') ? column('step_ms') : NaN):(column('normal_err_mean_deg')) with points linetype 2 pointtype 4 title "liquid, analytic", \
     csv using ((is('smoke', 'fd') || is('liquid', 'fd')) ? column('step_ms') : NaN):(column('normal_err_mean_deg')):(strcol('kind')) with labels left offset char 0.6, char 0.4 font ",10" notitle
