# Chapter 00: what fp16 buys and what it costs, one point per precision.
#   x  the diffusion pass's GPU time per step on the 128^2 grid, from the benchmark (bench/00.csv,
#      column diffuse_ms: one draw of diffuse.frag, which is one step at the default settings)
#   y  the largest |mass_drift| over the 400-step default runs of the page's figures block
#      (data/00-fp32.csv, data/00-fp16.csv), on a log scale: fp32 and fp16 differ by millions
# The runs of the figures block use the default resolution, 128, and one substep a step (the
# stats' substeps column says so; the script checks it), so the two columns describe the same work.
n = 128

# One number out of a CSV: the single row the filter keeps (stats fails when it keeps none).
stats bench.'/00.csv' using ((strcol('precision') eq 'fp32' && column('size') == n) ? column('diffuse_ms') : NaN) nooutput prefix 'ms32'
stats bench.'/00.csv' using ((strcol('precision') eq 'fp16' && column('size') == n) ? column('diffuse_ms') : NaN) nooutput prefix 'ms16'
if (ms32_records != 1 || ms16_records != 1) { print "00-precision-cost.gp: bench/00.csv should hold one fp32 and one fp16 row of size ", n; exit status 1 }
stats data.'/00-fp32.csv' using (abs(column('mass_drift'))):(column('substeps')) nooutput prefix 'drift32'
stats data.'/00-fp16.csv' using (abs(column('mass_drift'))):(column('substeps')) nooutput prefix 'drift16'
if (drift32_max_y != 1 || drift16_max_y != 1 || drift32_min_y != 1 || drift16_min_y != 1) { print "00-precision-cost.gp: the stats runs should take one substep a step"; exit status 1 }

# The two points as a little CSV of their own (with a header: style.gp reads one in every file).
set print $points
print "ms_per_step,mass_drift,precision"
print sprintf("%g,%g,fp32", ms32_max, drift32_max_x)
print sprintf("%g,%g,fp16", ms16_max, drift16_max_x)
unset print

set xlabel sprintf("diffusion pass, GPU ms per step on %d² (benchmark, quick mode)", n)
set ylabel "largest |mass drift| in 400 steps (relative)"
set logscale y
set format y "10^{%L}"
set yrange [1e-10:1]
set xrange [0:*]
set offsets 0, graph 0.2, 0, 0
set key off
plot $points using (column('ms_per_step')):(column('mass_drift')) with points linetype 1 pointsize 1.6, \
     $points using (column('ms_per_step')):(column('mass_drift')):(strcol('precision')) with labels offset 0,1.4
