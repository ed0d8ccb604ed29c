# Chapter 02: the speed of sound, measured. From bench/02-pulse.csv (written by bench02 beside
# 02.csv): a bump of 1 % of rho0 (radius 0.1) at the centre of a gas at rest at 128^2,
# c = sqrt(k gamma / rho0) = 1, no viscosity; every four steps the radius of its ring's crest,
# measured from the density field (front_radius), against the time t. The line is the front of a wave moving at exactly c
# from where the first measured crest was: r(t1) + c (t - t1).

file = bench.'/02-pulse.csv'
stats file using (column('t')):(column('front_radius')) nooutput prefix 'front'
stats file using (column('sound_speed')) nooutput prefix 'sound'
# The first crest measured: the row of the smallest t.
stats file using (column('t') == front_min_x ? column('front_radius') : NaN) nooutput prefix 'first'
c = sound_min
t1 = front_min_x
r1 = first_min

set xlabel "t (s)"
set ylabel "radius of the crest (box widths)"
set key bottom right
set xrange [0:0.45]
set yrange [0:0.5]
plot r1 + c * (x - t1) with lines linetype 7 dashtype 2 title sprintf("r(t₁) + c (t − t₁), c = %.3g", c), \
     file using (column('t')):(column('front_radius')) with points linetype 1 pointsize 0.9 title "crest measured from the density"
