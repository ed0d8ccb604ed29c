# Chapter 08: what a picture's accuracy costs. bench/08-render.csv, the ray caster on analytic
# volumes (a lit smoke puff, a liquid's iso-surface) at 16, 32, 64 and 128 steps a ray:
#   x  GPU ms of one picture (render_ms), log scale
#   y  the picture's RMS error against the same picture at 512 steps (error_rms), log scale
# One line per look; FXAA's own cost is a row of the table, not a point here.
set datafile missing NaN
look(l) = strcol('config') eq l ? column('error_rms') : NaN
set xlabel "GPU ms per picture (benchmark, quick mode), log scale"
set ylabel "RMS error against 512 steps (log scale)"
set logscale xy
set key top right
plot bench.'/08-render.csv' using (column('render_ms')):(look('raycast-smoke')):(sprintf('%d', column('steps'))) with linespoints linetype 1 title 'smoke: emission-absorption', \
     '' using (column('render_ms')):(look('raycast-smoke')):(sprintf('%d', column('steps'))) with labels offset 0,1 notitle, \
     '' using (column('render_ms')):(look('raycast-liquid')) with linespoints linetype 2 title 'liquid: first iso crossing, bisection', \
     '' using (column('render_ms')):(look('raycast-liquid')):(sprintf('%d', column('steps'))) with labels offset 0,-1 notitle
