# Chapter 05: the dam break's surge front against Martin & Moyce (1952). From data/05-dam-r0.05.csv
# (the small dam break's stats: t and front_x, the 99th percentile of x over the particles below
# a/4) and the experiment's table in book/reference/validation.md (05-martin-moyce.awk reads it):
# Z = front_x / a against T = t sqrt(2 g / a), a = 0.25, g = 9.81, the scene's.
a = 0.25
g = 9.81
T(t) = t * sqrt(2 * g / a)
experiment = '< awk -f book/plots/05-martin-moyce.awk book/reference/validation.md'

set xlabel "T = t √(2g/a)"
set ylabel "Z = x_{front} / a"
set key bottom right
set xrange [0:3.6]
set yrange [0:4.5]
plot 4 with lines linetype 7 dashtype 3 title "the box's far wall (Z = 4)", \
     data.'/05-dam-r0.05.csv' using (T(column('t'))):(column('front_x') / a) with lines linetype 1 title "the program: small dam break, 64², r = 0.05", \
     experiment using (column('T')):(column('Z')) with points linetype 2 pointsize 1.1 title "Martin and Moyce (1952), a = 2.25 in"
