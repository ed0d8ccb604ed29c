# Chapter 05: what compressibility buys. The k sweep of bench/05-compressibility.csv
# (bench::sweepStiffness: the dam break to a point of Martin & Moyce's, each run to a fixed
# simulated time): simulated seconds per wall second (realtime_factor) against the density error,
# max (ρ − ρ0) / ρ0 over the liquid during the run, each point labelled with its k; the dashed
# line is real time (a factor of 1): points above it run faster than the wall clock on the machine
# that built the book.
file = bench.'/05-compressibility.csv'
sweep(x) = strcol('config') eq 'sweep' ? x : NaN
name(k) = k >= 100 ? sprintf('%.0f', k) : sprintf('%.3g', k)

set xlabel "density error, max (ρ − ρ₀) / ρ₀ in the liquid"
set ylabel "simulated s per wall s (realtime factor)"
set logscale xy
set offsets graph 0.05, graph 0.2, graph 0.1, graph 0.1
set key top right
# The y range holds the real-time line even when every run is slower or faster than it.
stats file using (sweep(column('realtime_factor'))) nooutput prefix 'rt'
set yrange [(rt_min < 0.5 ? rt_min / 2 : 0.25):(rt_max > 2 ? rt_max * 2 : 4)]
set arrow from graph 0, first 1 to graph 1, first 1 nohead linetype 2 dashtype 2
plot file using (sweep(column('density_error'))):(column('realtime_factor')) with linespoints linetype 1 title 'k swept', \
     file using (sweep(column('density_error'))):(column('realtime_factor')):('k = '.name(column('k'))) with labels left offset char 1, char 0.6 notitle, \
     NaN with lines linetype 2 dashtype 2 title 'real time'
